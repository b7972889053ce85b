"""wire_check_gen.py refuses what it does not understand, saying where, and sizes what it does.

Run by ctest as "wire: wire_check_gen.py"; the argument is lcmtypes/, where the generator is."""

import os
import subprocess
import sys
import tempfile
import unittest

LCMTYPES = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../../lcmtypes")
sys.path.insert(0, LCMTYPES)

from lcm_grammar import LcmSyntaxError, check_types, parse  # noqa: E402
from wire_check_gen import smallest_sizes  # noqa: E402


def structs_of(text):
    structs = parse(text, "t.lcm", "diddy")
    check_types(structs)
    return structs


class Refusals(unittest.TestCase):
    def assertRefused(self, text, line, words):
        with self.assertRaises(LcmSyntaxError) as refused:
            smallest_sizes(structs_of(text))
        self.assertEqual(str(refused.exception).split(": ", 1)[0], f"t.lcm:{line}")
        self.assertIn(words, str(refused.exception))

    def test_each_mistake_is_named_with_its_line(self):
        self.assertRefused("package diddy;\nstruct a_t {\n  int32_t x\n}", 4, "expected ';' after a member")
        self.assertRefused("package robot;", 1, "expected package diddy")
        self.assertRefused("package diddy;\nstruct a_t {\n double y[n];\n}", 3, "n is not an earlier member")
        self.assertRefused("package diddy; struct a_t { double n; double y[n]; }", 1, "must be a plain integer member")
        self.assertRefused("package diddy; struct a_t {\n foo_t x; }", 2, "unknown type foo_t")
        self.assertRefused("package diddy; struct a_t { a_t x; }", 1, "cannot contain itself")
        self.assertRefused("package diddy; /* open\n\n struct a_t { }", 1, "never ends")
        self.assertRefused("package diddy; enum e_t { A = 1 };", 1, "only structs are supported")
        self.assertRefused("package diddy; struct a_t { const int8_t A = 300; }", 1, "300 does not fit in int8_t")
        self.assertRefused("package diddy; struct a_t { int32_t x; int8_t x; }", 1, "declared twice")
        self.assertRefused("package diddy; struct a_t { int32_t x; #\n }", 1, "unexpected character '#'")

    def test_the_generator_exits_1_with_the_message(self):
        with tempfile.TemporaryDirectory() as folder:
            bad = os.path.join(folder, "bad_t.lcm")
            with open(bad, "w") as file:
                file.write("package diddy;\n\nstruct bad_t { int32_t x; double y[z]; }\n")
            run = subprocess.run([sys.executable, os.path.join(LCMTYPES, "wire_check_gen.py"), "--template",
                                  os.path.join(LCMTYPES, "wire_check.hpp.in"), "--output",
                                  os.path.join(folder, "out.hpp"), bad], capture_output=True, text=True)
            self.assertEqual(run.returncode, 1)
            self.assertIn(f"{bad}:3: array dimension z is not an earlier member", run.stderr)
            self.assertFalse(os.path.exists(os.path.join(folder, "out.hpp")))


class Sizes(unittest.TestCase):
    def test_the_smallest_encoding_of_each_construct(self):
        sizes = smallest_sizes(structs_of("""package diddy;
            // comments /* of */ both kinds
            struct leaf_t { string s; boolean b; byte c[3]; }
            struct node_t { int16_t n; node_t kids[n]; diddy.leaf_t leaf; }   /* recursion through an array */
            struct grid_t {
                int8_t n, m;
                double fixed[2][3];
                float var[n][2];
                leaf_t leaves[2];
                const int32_t A = 1, B = -2; const double PI = 3.14;
            }"""))
        self.assertEqual(sizes["leaf_t"], 5 + 1 + 3)
        self.assertEqual(sizes["node_t"], 2 + 9)
        self.assertEqual(sizes["grid_t"], 1 + 1 + 2 * 3 * 8 + 0 + 2 * 9)


if __name__ == "__main__":
    unittest.main()
