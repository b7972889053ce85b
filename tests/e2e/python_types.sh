#!/usr/bin/env bash
# Every bus type has a generated Python module that encodes and decodes (Python 3).
source "$(dirname "$0")/lib.sh"
: "${DIDDY_LCMTYPES_PYTHON:?set by CMake}"

PYTHONPATH=$DIDDY_LCMTYPES_PYTHON python3 - "$DIDDY_LCM_TYPE_COUNT" <<'PY' || fail "the Python types do not round-trip"
import importlib, pkgutil, sys
import diddy
names = sorted(m.name for m in pkgutil.iter_modules(diddy.__path__))
assert len(names) == int(sys.argv[1]), f"{len(names)} modules for {sys.argv[1]} types: {names}"
for name in names:
    cls = getattr(importlib.import_module("diddy." + name), name)
    encoded = cls().encode()
    assert cls.decode(encoded).encode() == encoded, name
request = diddy.host_request_t()
request.verb, request.component = "stop", "echo"
assert diddy.host_request_t.decode(request.encode()).component == "echo"
print(f"ok - {len(names)} Python types round-trip")
PY
