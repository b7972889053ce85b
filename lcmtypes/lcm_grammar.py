"""A parser for the part of the LCM type language that diddy's lcmtypes/*.lcm use.

It exists so that wire_check_gen.py works from what the files say, not from patterns that
happen to match today's files: anything outside this grammar is an error naming the file,
the line and what was expected, and the build stops there.

    file     := 'package' NAME ';' struct* EOF
    struct   := 'struct' NAME '{' (member | const)* '}' ';'?
    member   := type NAME dims (',' NAME dims)* ';'
    dims     := ('[' (INTEGER | NAME) ']')*         NAME: an earlier integer member
    const    := 'const' type NAME '=' number (',' NAME '=' number)* ';'
    type     := PRIMITIVE | 'string' | NAME | PACKAGE '.' NAME
    comments := '//' to the end of the line, '/*' to '*/'
"""

from dataclasses import dataclass, field
import re

# Bytes each primitive takes on the wire (LCM encodes them big-endian, booleans as one byte).
PRIMITIVE_SIZES = {
    "int8_t": 1, "int16_t": 2, "int32_t": 4, "int64_t": 8,
    "float": 4, "double": 8, "boolean": 1, "byte": 1,
}
INTEGER_TYPES = {"int8_t": 8, "int16_t": 16, "int32_t": 32, "int64_t": 64}
STRING = "string"


class LcmSyntaxError(Exception):
    """What is wrong, where: printed as 'file:line: message' by the generator."""

    def __init__(self, path, line, message):
        super().__init__(f"{path}:{line}: {message}")


@dataclass
class Dimension:
    size: int | None = None        # a fixed dimension: [3]
    count_member: str | None = None  # a variable one: [n_loads], an earlier integer member

    @property
    def variable(self):
        return self.count_member is not None


@dataclass
class Member:
    type_name: str                 # a primitive, "string", or a struct's name without package
    name: str
    dims: list[Dimension]
    line: int


@dataclass
class Struct:
    name: str
    members: list[Member]
    path: str
    line: int


@dataclass
class Token:
    kind: str   # "name", "number", "symbol" or "end"
    text: str
    line: int


_TOKEN = re.compile(r"""
      (?P<space>[ \t\r\f\v]+)
    | (?P<newline>\n)
    | (?P<line_comment>//[^\n]*)
    | (?P<block_comment>/\*)
    | (?P<number>(0[xX][0-9a-fA-F]+|([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?))
    | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
    | (?P<symbol>[{}\[\];,=.+-])
""", re.VERBOSE)


def tokenize(text, path):
    """Splits one file into tokens, dropping white space and comments but counting lines."""
    tokens, line, at = [], 1, 0
    while at < len(text):
        match = _TOKEN.match(text, at)
        if not match:
            raise LcmSyntaxError(path, line, f"unexpected character {text[at]!r}")
        kind = match.lastgroup
        if kind == "newline":
            line += 1
        elif kind == "block_comment":
            end = text.find("*/", match.end())
            if end < 0:
                raise LcmSyntaxError(path, line, "a /* comment that never ends (expected */)")
            line += text.count("\n", at, end)
            at = end + 2
            continue
        elif kind in ("number", "name", "symbol"):
            tokens.append(Token(kind, match.group(), line))
        at = match.end()
    tokens.append(Token("end", "end of file", line))
    return tokens


class _Parser:
    def __init__(self, text, path, package):
        self.tokens = tokenize(text, path)
        self.at = 0
        self.path = path
        self.package = package

    # --- token helpers -------------------------------------------------------------------
    def peek(self):
        return self.tokens[self.at]

    def fail(self, message, token=None):
        raise LcmSyntaxError(self.path, (token or self.peek()).line, message)

    def take(self, kind, text=None, what=None):
        token = self.peek()
        if token.kind != kind or (text is not None and token.text != text):
            expected = what or (repr(text) if text else kind)
            self.fail(f"expected {expected}, found {token.text!r}")
        self.at += 1
        return token

    def accept(self, text):
        if self.peek().kind == "symbol" and self.peek().text == text:
            self.at += 1
            return True
        return False

    # --- grammar -------------------------------------------------------------------------
    def parse_file(self):
        self.take("name", "package", "'package " + self.package + ";' first")
        package = self.take("name", what="a package name")
        if package.text != self.package:
            self.fail(f"expected package {self.package}, found {package.text}", package)
        self.take("symbol", ";")
        structs = []
        while self.peek().kind != "end":
            structs.append(self.parse_struct())
        return structs

    def parse_struct(self):
        keyword = self.take("name", what="'struct'")
        if keyword.text != "struct":
            self.fail(f"expected 'struct', found {keyword.text!r} (only structs are supported)", keyword)
        name = self.take("name", what="a struct name")
        self.take("symbol", "{")
        members, names = [], {}
        while not self.accept("}"):
            if self.peek().kind == "end":
                self.fail(f"expected '}}' to close struct {name.text}")
            if self.peek().kind == "name" and self.peek().text == "const":
                self.parse_const()
                continue
            for member in self.parse_members(names):
                names[member.name] = member
                members.append(member)
        self.accept(";")
        return Struct(name.text, members, self.path, name.line)

    def parse_type(self):
        token = self.take("name", what="a type")
        if self.accept("."):
            if token.text != self.package:
                self.fail(f"expected a type of package {self.package}, found package {token.text}", token)
            token = self.take("name", what="a type name after '.'")
        return token

    def parse_members(self, earlier):
        type_token = self.parse_type()
        members = []
        while True:
            name = self.take("name", what="a member name")
            if name.text in earlier or any(m.name == name.text for m in members):
                self.fail(f"member {name.text} is declared twice", name)
            dims = []
            while self.accept("["):
                dims.append(self.parse_dimension(earlier))
                self.take("symbol", "]")
            members.append(Member(type_token.text, name.text, dims, name.line))
            if not self.accept(","):
                break
        self.take("symbol", ";", "';' after a member")
        return members

    def parse_dimension(self, earlier):
        token = self.peek()
        if token.kind == "number":
            self.at += 1
            if not re.fullmatch(r"[0-9]+", token.text):
                self.fail(f"expected a whole number of elements, found {token.text}", token)
            return Dimension(size=int(token.text))
        name = self.take("name", what="an array dimension (a number or an earlier integer member)")
        count = earlier.get(name.text)
        if count is None:
            self.fail(f"array dimension {name.text} is not an earlier member of this struct", name)
        if count.type_name not in INTEGER_TYPES or count.dims:
            self.fail(f"array dimension {name.text} must be a plain integer member, "
                      f"it is {count.type_name}{'[]' * len(count.dims)}", name)
        return Dimension(count_member=name.text)

    def parse_const(self):
        self.take("name", "const")
        type_token = self.parse_type()
        if type_token.text not in PRIMITIVE_SIZES or type_token.text in ("boolean", "byte"):
            self.fail(f"expected a number type for a const, found {type_token.text}", type_token)
        while True:
            self.take("name", what="a const name")
            self.take("symbol", "=", "'=' and a value")
            sign = -1 if self.accept("-") else 1
            if sign == 1:
                self.accept("+")
            value = self.take("number", what="a number")
            self.check_const_value(type_token.text, sign, value)
            if not self.accept(","):
                break
        self.take("symbol", ";", "';' after a const")

    def check_const_value(self, type_name, sign, token):
        if type_name not in INTEGER_TYPES:
            return  # the tokenizer already made sure it is a number
        if not re.fullmatch(r"[0-9]+|0[xX][0-9a-fA-F]+", token.text):
            self.fail(f"expected a whole number for {type_name}, found {token.text}", token)
        value = sign * int(token.text, 0)
        bits = INTEGER_TYPES[type_name]
        if not -(1 << (bits - 1)) <= value < (1 << (bits - 1)):
            self.fail(f"{value} does not fit in {type_name}", token)


def parse(text, path, package):
    """The structs of one .lcm file, in the order they are written."""
    return _Parser(text, path, package).parse_file()


def check_types(structs):
    """Every member's type is a primitive, string, or a struct that some file declares."""
    known = {}
    for struct in structs:
        if struct.name in known:
            other = known[struct.name]
            raise LcmSyntaxError(struct.path, struct.line,
                                 f"struct {struct.name} is also declared in {other.path}:{other.line}")
        known[struct.name] = struct
    for struct in structs:
        for member in struct.members:
            if member.type_name not in PRIMITIVE_SIZES and member.type_name != STRING \
                    and member.type_name not in known:
                raise LcmSyntaxError(struct.path, member.line,
                                     f"expected a primitive, string or a struct of the package, "
                                     f"found unknown type {member.type_name}")
    return known
