#!/usr/bin/env bash
# Rewrites the generated schema section of cases/README.md (between the schema:begin and
# schema:end markers) from `porebench schema`, i.e. from the parameter tables of the modules.
# Usage: tools/update-schema.sh [path/to/porebench]   (default build/release/harness/porebench)
# The test SceneSchema.CasesReadmeMatchesTheParameterTables fails until this has been run.
set -euo pipefail
cd "$(dirname "$0")/.."
porebench="${1:-build/release/harness/porebench}"
"$porebench" schema > /tmp/porebench-schema.md
python3 - cases/README.md /tmp/porebench-schema.md <<'PY'
import sys
readme, schema = sys.argv[1], open(sys.argv[2]).read()
text = open(readme).read()
begin, end = "<!-- schema:begin -->\n", "<!-- schema:end -->"
i, j = text.index(begin) + len(begin), text.index(end)
open(readme, "w").write(text[:i] + schema + text[j:])
PY
echo "updated cases/README.md"
