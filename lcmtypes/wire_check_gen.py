#!/usr/bin/env python3
"""Writes diddy/wire_check.hpp: a check, per LCM type, that bytes are a well-formed encoding.

    wire_check_gen.py --template wire_check.hpp.in --output .../diddy/wire_check.hpp a_t.lcm b_t.lcm ...

The generated code walks an encoding the way LCM 1.3.1's generated decode reads it (members in
declaration order, big-endian primitives, int32-prefixed strings, arrays element by element,
nested structs without a fingerprint) and refuses what would make that decode throw or
allocate without bound. Anything in a .lcm file that this generator does not understand stops
the build with the file, the line and what was expected.
"""

import argparse
import os
import sys

from lcm_grammar import (INTEGER_TYPES, PRIMITIVE_SIZES, STRING, LcmSyntaxError, check_types,
                         parse)

PACKAGE = "diddy"
STRING_SMALLEST = 5  # an int32 length of 1 and the NUL
INT_MAX = 2**31 - 1


def smallest_sizes(structs):
    """The fewest bytes each struct's fields take: strings empty, variable arrays empty.

    A struct that contains itself other than through a variable array has no finite encoding;
    that is an error (lcm-gen would emit a class that cannot exist either)."""
    known = {s.name: s for s in structs}
    sizes, visiting = {}, []

    def element_size(type_name, struct, member):
        if type_name in PRIMITIVE_SIZES:
            return PRIMITIVE_SIZES[type_name]
        if type_name == STRING:
            return STRING_SMALLEST
        if type_name in visiting:
            chain = " -> ".join(visiting[visiting.index(type_name):] + [type_name])
            raise LcmSyntaxError(struct.path, member.line,
                                 f"{chain}: a struct cannot contain itself except through a variable array")
        return size_of(known[type_name])

    def size_of(struct):
        if struct.name not in sizes:
            visiting.append(struct.name)
            total = 0
            for member in struct.members:
                if any(d.variable for d in member.dims):
                    continue  # a count of 0 is always possible
                count = 1
                for dim in member.dims:
                    count *= dim.size
                total += count * element_size(member.type_name, struct, member)
            visiting.pop()
            if total > INT_MAX:
                raise LcmSyntaxError(struct.path, struct.line,
                                     f"struct {struct.name} takes at least {total} bytes: more than an LCM message can")
            sizes[struct.name] = total
        return sizes[struct.name]

    for struct in structs:
        size_of(struct)
    return sizes


class StructEmitter:
    """The body of Checker<diddy::NAME>::fields, member by member."""

    def __init__(self, struct, sizes):
        self.struct = struct
        self.sizes = sizes
        self.counts = {d.count_member for m in struct.members for d in m.dims if d.variable}
        self.lines = []

    def line(self, depth, text):
        self.lines.append("    " * depth + text)

    def element_smallest(self, type_name):
        if type_name in PRIMITIVE_SIZES:
            return PRIMITIVE_SIZES[type_name]
        if type_name == STRING:
            return STRING_SMALLEST
        return self.sizes[type_name]

    def check_one(self, depth, type_name, place):
        """One string or struct (primitives are skipped in bulk by their callers)."""
        if type_name == STRING:
            self.line(depth, f"if (!in.string({place})) return false;")
        else:
            self.line(depth, f"if (!Checker<{PACKAGE}::{type_name}>::fields(in, {place})) return false;")

    def emit(self):
        self.line(1, "if (!in.nesting_allowed(at)) return false;")
        for member in self.struct.members:
            self.line(1, f"// {member.type_name} {member.name}" + "".join(
                f"[{d.count_member or d.size}]" for d in member.dims))
            if member.dims:
                self.emit_array(member)
            elif member.name in self.counts:
                width = INTEGER_TYPES[member.type_name] // 8
                self.line(1, f"std::int64_t count_{member.name} = 0;")
                self.line(1, f'if (!in.integer({width}, Place::field(at, "{member.name}"), count_{member.name})) '
                             "return false;")
            elif member.type_name in PRIMITIVE_SIZES:
                self.line(1, f'if (!in.skip({PRIMITIVE_SIZES[member.type_name]}, Place::field(at, "{member.name}"))) '
                             "return false;")
            else:
                self.check_one(1, member.type_name, f'Place::field(at, "{member.name}")')
        self.line(1, "return true;")
        return self.lines

    def emit_array(self, member):
        self.line(1, "{")
        self.line(2, f'const Place field = Place::field(at, "{member.name}");')
        variable = any(d.variable for d in member.dims)
        primitive = member.type_name in PRIMITIVE_SIZES
        if variable:
            counts = ", ".join(f'{{count_{d.count_member}, "{d.count_member}"}}' if d.variable
                               else f"{{{d.size}, nullptr}}" for d in member.dims)
            self.line(2, f"const Count counts[] = {{{counts}}};")
            self.line(2, "std::uint64_t elements = 0;")
            self.line(2, f"if (!in.counts_fit(field, counts, {len(member.dims)}, "
                         f"{self.element_smallest(member.type_name)}, elements)) return false;")
            if primitive:
                self.line(2, f"if (!in.skip(elements * {PRIMITIVE_SIZES[member.type_name]}, field)) return false;")
        elif primitive:
            total = PRIMITIVE_SIZES[member.type_name]
            for dim in member.dims:
                total *= dim.size
            self.line(2, f"if (!in.skip({total}, field)) return false;")
        if not primitive:
            self.emit_loops(member)
        self.line(1, "}")

    def emit_loops(self, member):
        outer = "field"
        for level, dim in enumerate(member.dims):
            depth = 2 + level
            bound = f"count_{dim.count_member}" if dim.variable else str(dim.size)
            self.line(depth, f"for (std::int64_t i{level} = 0; i{level} < {bound}; ++i{level}) {{")
            self.line(depth + 1, f"const Place element{level} = Place::element({outer}, i{level});")
            outer = f"element{level}"
        self.check_one(2 + len(member.dims), member.type_name, outer)
        for level in reversed(range(len(member.dims))):
            self.line(2 + level, "}")


def declarations(structs, sizes):
    out = []
    for struct in structs:
        out += [f"template <>",
                f"struct Checker<{PACKAGE}::{struct.name}> {{",
                f'    static constexpr const char* name = "{struct.name}";',
                f"    static constexpr std::uint64_t smallest = {sizes[struct.name]};",
                f"    static bool fields(Reader& in, const Place& at) noexcept;",
                f"}};", ""]
    return out


def definitions(structs, sizes):
    out = []
    for struct in structs:
        out.append(f"// {os.path.basename(struct.path)}")
        out.append(f"inline bool Checker<{PACKAGE}::{struct.name}>::fields(Reader& in, const Place& at) noexcept {{")
        out += StructEmitter(struct, sizes).emit()
        out += ["}", ""]
    return out


def generate(template, lcm_paths):
    structs = []
    for path in lcm_paths:
        with open(path, encoding="utf-8") as file:
            structs += parse(file.read(), path, PACKAGE)
    check_types(structs)
    structs.sort(key=lambda s: s.name)
    sizes = smallest_sizes(structs)
    includes = "\n".join(f'#include "{PACKAGE}/{s.name}.hpp"' for s in structs)
    checkers = "\n".join(declarations(structs, sizes) + definitions(structs, sizes))
    for marker in ("@INCLUDES@", "@CHECKERS@"):
        if template.count(marker) != 1:
            raise ValueError(f"the template must hold {marker} exactly once")
    return template.replace("@INCLUDES@", includes).replace("@CHECKERS@", checkers.rstrip() + "\n")


def main():
    arguments = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    arguments.add_argument("--template", required=True, help="wire_check.hpp.in")
    arguments.add_argument("--output", required=True, help="the header to write")
    arguments.add_argument("lcm_files", nargs="+")
    options = arguments.parse_args()
    try:
        with open(options.template, encoding="utf-8") as file:
            header = generate(file.read(), options.lcm_files)
    except (LcmSyntaxError, ValueError, OSError) as error:
        print(f"wire_check_gen: {error}", file=sys.stderr)
        return 1
    # Written beside and renamed, so that an interrupted build never leaves half a header.
    os.makedirs(os.path.dirname(os.path.abspath(options.output)), exist_ok=True)
    partial = options.output + ".partial"
    with open(partial, "w", encoding="utf-8") as file:
        file.write(header)
    os.replace(partial, options.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
