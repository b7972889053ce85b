"""docs/configuration.md is the one home of every config key (check_config_tables.py runs this).

- Every key the code reads is in a table of its section in docs/configuration.md: the keys are
  the string literals the code passes to diddy::Config's getters (`config.get<double>("rate"`,
  `get_choice`, `get_array<3>`, `get_strings`, `contains`) or, as the first argument after the
  config, to a helper (`ms_key(config, "refresh_ms"`); SECTIONS says which folders read which
  section. A section is a heading of docs/configuration.md naming it in brackets (`## [simulator]`,
  `### [thunderborg] and [picoborg_rev]: ...`); its tables are those up to the next heading of
  its level or above, also under its own lower headings (`### The sensor profile`).
- No other document has a table of keys with their defaults (`| key | default | ...`): it would
  be a second home, which drifts.
- No source file's header comment re-describes keys: more than MAX_HEADER_KEYS lines of
  `key = value` in the comment a file begins with. It says what the file is for and points to
  the section (`// Config: [simulator] in docs/configuration.md`).
"""
import os
import re

from check_links import ROOT  # noqa: E402  the same repository

# The folders (or files) whose code reads each section's keys. A folder of components/ that reads
# keys but is in none is reported, so that a new component cannot go unchecked.
SECTIONS = {
    "host": ["core/host/host_config.cpp"],
    "batch": ["core/host/batch_run.cpp"],
    "NAME.isolation": ["core/host/isolation/isolation_settings.cpp"],
    "simulator": ["components/simulator"],
    "magnetometer": ["components/magnetometer"],
    "accelerometer": ["components/accelerometer"],
    "range": ["components/range"],
    "traffic": ["components/traffic"],
    "dispatcher": ["components/dispatcher"],
    "pathfinder": ["components/pathfinder"],
    "robot": ["components/robot"],
    "adaptation": ["components/adaptation"],
    "control_panel": ["components/control_panel"],
    "command_log": ["components/command_log"],
    "fake_world": ["components/fakes/fake_world"],
    "thunderborg": ["components/hw/thunderborg", "components/hw/motor_driver", "components/hw/driver_common"],
    "picoborg_rev": ["components/hw/picoborg_rev", "components/hw/motor_driver", "components/hw/driver_common"],
    "xloborg": ["components/hw/xloborg", "components/hw/driver_common"],
    "ultraborg": ["components/hw/ultraborg", "components/hw/driver_common"],
}
# Keys the code makes of parts, which the scan cannot see: the simulator's noise(config, "mag", "ut")
# reads mag_noise_ut, mag_bias_ut and mag_dropout. The helper's literals are parts, not keys; the
# keys it makes are listed here, so that they are checked too.
COMPOSED = {
    "simulator": ("noise", ["mag_noise_ut", "mag_bias_ut", "mag_dropout",
                            "accel_noise_mps2", "accel_bias_mps2", "accel_dropout"]),
}
MAX_HEADER_KEYS = 3
HEADER_FOLDERS = ["components", "apps", "core/host"]

CONFIG = r"\b(?:config|config\(\)|host|keys)"
GETTER = re.compile(CONFIG + r"\s*\.\s*(?:get\s*<[^<>()]*>|get_choice|get_array\s*<\s*\d+\s*>|get_strings|contains)"
                    r"\s*\(\s*\"([a-z][a-z0-9_]*)\"")
HELPER = re.compile(r"\b([a-z_]+)\s*\(\s*" + CONFIG + r"\s*,\s*\"([a-z][a-z0-9_]*)\"")
HEADING = re.compile(r"^(#+)\s+(.*)$")
CODE = re.compile(r"`([^`]+)`")
KEY_LINE = re.compile(r"^//\s+[a-z_][a-z0-9_]*\s*=\s")


def sources(paths):
    for path in paths:
        full = os.path.join(ROOT, path)
        if os.path.isfile(full):
            yield full
            continue
        for folder, _, files in os.walk(full):
            for name in sorted(files):
                if name.endswith((".cpp", ".hpp")):
                    yield os.path.join(folder, name)


def keys_read(paths, composer=None):
    found = set()
    for path in sources(paths):
        with open(path, encoding="utf-8") as file:
            text = file.read()
        found.update(GETTER.findall(text))
        found.update(key for helper, key in HELPER.findall(text) if helper != composer)
    return found


def documented(text):
    """{section: set of keys in its tables} of docs/configuration.md."""
    sections = {}
    open_sections = []  # (level, names) of the headings that name sections, innermost last
    for line in text.splitlines():
        heading = HEADING.match(line)
        if heading:
            level = len(heading.group(1))
            open_sections = [(lvl, names) for lvl, names in open_sections if lvl < level]
            names = re.findall(r"\[([A-Za-z_.]+)\]", heading.group(2))
            if names:
                open_sections.append((level, names))
            continue
        if line.startswith("|") and open_sections:
            first = line.strip().strip("|").split("|")[0]
            cell = first
            while True:  # what is in parentheses is not a key (as check_config_tables.keys)
                stripped = re.sub(r"\([^()]*\)", "", cell)
                if stripped == cell:
                    break
                cell = stripped
            for name in open_sections[-1][1]:
                sections.setdefault(name, set()).update(CODE.findall(cell))
    return sections


def undocumented_keys():
    with open(os.path.join(ROOT, "docs/configuration.md"), encoding="utf-8") as file:
        sections = documented(file.read())
    found = []
    for section, paths in SECTIONS.items():
        composer, composed = COMPOSED.get(section, (None, []))
        read = keys_read(paths, composer) | set(composed)
        missing = sorted(read - sections.get(section, set()))
        if missing:
            found.append(f"docs/configuration.md: [{section}] lacks {', '.join('`' + k + '`' for k in missing)}, which "
                         f"{' and '.join(paths)} read{'s' if len(paths) == 1 else ''}; add a row to its table")
    mapped = {path for paths in SECTIONS.values() for path in paths}
    for folder, _, files in os.walk(os.path.join(ROOT, "components")):
        relative = os.path.relpath(folder, ROOT)
        if any(relative == path or relative.startswith(path + "/") for path in mapped):
            continue
        direct = [os.path.join(relative, name) for name in files if name.endswith((".cpp", ".hpp"))]
        if keys_read(direct):
            found.append(f"{relative} reads config keys but tests/docs/config_keys.py maps it to no section of "
                         "docs/configuration.md; add it to SECTIONS and its keys to the section's table")
    return found


def second_homes(names):
    found = []
    for name in names:
        if name == "docs/configuration.md" or not name.endswith(".md"):
            continue
        with open(os.path.join(ROOT, name), encoding="utf-8") as file:
            for number, line in enumerate(file, 1):
                cells = [cell.strip().lower() for cell in line.strip().strip("|").split("|")] if line.startswith("|") else []
                if len(cells) > 1 and cells[0] == "key" and "default" in cells:
                    found.append(f"{name}:{number}: a table of keys with their defaults; keys are described once, in "
                                 "docs/configuration.md: link to its section instead")
    return found


def header_descriptions():
    found = []
    for path in sources(HEADER_FOLDERS):
        with open(path, encoding="utf-8") as file:
            header = []
            for line in file:
                if not line.startswith("//") and not line.startswith("#pragma"):
                    break
                header.append(line)
        described = sum(1 for line in header if KEY_LINE.match(line))
        if described > MAX_HEADER_KEYS:
            found.append(f"{os.path.relpath(path, ROOT)}: its header comment describes {described} keys "
                         "(`key = value` lines); say what the file is for and point to docs/configuration.md's "
                         "section (// Config: [name] in docs/configuration.md)")
    return found


def problems(names):
    return undocumented_keys() + second_homes(names) + header_descriptions()
