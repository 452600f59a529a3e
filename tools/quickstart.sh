#!/usr/bin/env bash
# Quick start, command 1: install missing Debian packages, configure and build (Release),
# then run the quick validation suite. The report lands in report-quick/ (open report.html).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
build/release/harness/porebench suite quick --out report-quick
echo "report: $(pwd)/report-quick/report.html" >&2
