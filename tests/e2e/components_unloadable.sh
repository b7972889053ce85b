#!/usr/bin/env bash
# Every component the build makes must be unloadable: no STB_GNU_UNIQUE symbol may pin it.
source "$(dirname "$0")/lib.sh"

count=0
while IFS= read -r library; do
  count=$((count + 1))
  unique=$(readelf -W --dyn-syms "$library" | grep -c UNIQUE || true)
  [ "$unique" -eq 0 ] || fail "$library has $unique STB_GNU_UNIQUE symbols: build it with diddy_add_component"
done < <(find "$DIDDY_COMPONENTS" -name '*.so')
[ "$count" -gt 0 ] || fail "no component found under $DIDDY_COMPONENTS"
echo "ok - $count components, none with STB_GNU_UNIQUE symbols"

# And the check itself can tell: the deliberately pinned test component has them.
pinned=$(readelf -W --dyn-syms "$DIDDY_TEST_COMPONENTS/echo_pinned.so" | grep -c UNIQUE || true)
[ "$pinned" -gt 0 ] || fail "echo_pinned.so has no UNIQUE symbol: this check could not see one"
echo "ok - the check sees the UNIQUE symbols of echo_pinned.so"
