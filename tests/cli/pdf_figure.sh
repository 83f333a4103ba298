#!/bin/sh
# trace plot -o FILE.pdf --width column: a PDF (its header) of one page, 252 pt (3.5 in) wide, by poppler's
# pdfinfo; without pdfinfo the test is skipped (ctest: SKIP_REGULAR_EXPRESSION).
# Usage: pdf_figure.sh GAP8SIM TRACE OUT.pdf
set -eu
"$1" trace plot "$2" --width column -o "$3"
head -c 8 "$3"
echo
if ! command -v pdfinfo > /dev/null; then
    echo "pdfinfo not installed: SKIPPED"
    exit 0
fi
pdfinfo "$3"
