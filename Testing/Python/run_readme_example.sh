#!/usr/bin/env bash
# The README's "Scripting" example, run as it says (scripts/gve-launch
# pvpython my_script.py) from a folder outside the checkout: it must run to
# the end and write its two pictures there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The first ```python block after "## Scripting".
/usr/bin/python3 - "$root/README.md" "$work/my_script.py" <<'PY'
import sys
text = open(sys.argv[1]).read()
section = text[text.index("## Scripting"):]
block = section[section.index("```python\n") + len("```python\n"):]
open(sys.argv[2], "w").write(block[:block.index("```")])
PY
cd "$work"
"$root/scripts/gve-launch" pvpython my_script.py
for f in regions.png histogram.png; do
  [ -s "$work/$f" ] || { echo "the README example wrote no $f"; exit 1; }
done
echo "the README example ran from $work and wrote regions.png and histogram.png"
