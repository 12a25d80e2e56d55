#!/usr/bin/env bash
# Regenerates the key tables of docs/case-reference.md and docs/case-reference/*.md from the
# declared case keys (`riley keys --group NAME`): every block
#   <!-- keys: NAME -->
#   ...
#   <!-- end keys -->
# is replaced by the table of the key group NAME. tests/sim/test_case_schema.cpp fails when a
# table differs from the declarations. Usage: scripts/update-case-reference.sh [RILEY]
set -euo pipefail
cd "$(dirname "$0")/.."
riley=${1:-build/bin/riley}
[ -x "$riley" ] || { echo "update-case-reference: no $riley (build first: scripts/build.sh)" >&2; exit 1; }
/usr/bin/python3 - "$riley" docs/case-reference.md docs/case-reference/*.md <<'PY'
import re, subprocess, sys, os, tempfile
riley, files = sys.argv[1], sys.argv[2:]
block = re.compile(r'(<!-- keys: (\w+) -->\n)(.*?)(<!-- end keys -->)', re.S)
for path in files:
    text = open(path, encoding='utf-8').read()
    def table(m):
        out = subprocess.run([riley, 'keys', '--group', m.group(2)], check=True,
                             capture_output=True, text=True).stdout
        return m.group(1) + out + m.group(4)
    new = block.sub(table, text)
    if new != text:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or '.')
        with os.fdopen(fd, 'w', encoding='utf-8') as f:
            f.write(new)
        os.replace(tmp, path)
        print('updated', path)
PY
