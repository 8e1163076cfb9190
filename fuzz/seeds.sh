#!/usr/bin/env bash
# Makes the seed corpus of every fuzz target under OUT (OUT/NAME/), from the
# repository's own files, and prints nothing:
#   case, calibrate, study  every *.ini under cases/ and fuzz/seeds/ (study
#                           files, flow tables); case also fuzz/seeds/case/*.csv
#   set                     each *.ini of cases/ turned into --set arguments,
#                           "SECTION.KEY=VALUE" a line, after the name of the
#                           file they apply to (fuzz_set.c)
#   units                   every value of every *.ini, one a file
#   report                  report/report.md, whole and cut at its "## " headings
#   claims                  report/claims.ini, whole and one claim a file
#   json                    fuzz/seeds/json/*.json (metrics and study summaries)
#   studytab                fuzz/seeds/studytab/*.csv (study tables)
#   png                     the smallest of figures/*.png (a figure takes 0.2 s
#                           an input), fuzz/seeds/png/*.png (small, of each
#                           colour type)
#   csv                     figures/*.csv, their first 40 lines (the same
#                           columns; a whole file is up to 900 kB)
# Each target's fuzz/regressions/NAME/ is added to its seeds too.
# usage: fuzz/seeds.sh OUT   (from the repository's top folder)
set -euo pipefail
out=$1
rm -rf "$out"
targets=(case set units calibrate study report claims json studytab png csv)
for t in "${targets[@]}"; do mkdir -p "$out/$t"; done

# A seed's name: its source path with '/' written '_'.
flat() { printf '%s' "${1//\//_}"; }

mapfile -t inis < <(find cases fuzz/seeds -name '*.ini' | LC_ALL=C sort)
for f in "${inis[@]}"; do
  for t in case calibrate study; do cp "$f" "$out/$t/$(flat "$f")"; done
done
for f in fuzz/seeds/case/*.csv; do cp "$f" "$out/case/$(flat "$f")"; done

# --set arguments: the entries of a file, comments and continuations as
# ini_doc reads them are not undone here (a seed need only be close).
set_files=(transient-100bar.ini clearance-100bar.ini table1-flow.ini static-100bar.ini
  valves/paper.ini)
i=0
for f in "${inis[@]}"; do
  { printf '%s\n' "${set_files[i % ${#set_files[@]}]}"
    awk '/^[[:space:]]*[;#]/ { next }
         /^[[:space:]]*\[/ { s = $0; gsub(/[][[:space:]]/, "", s); next }
         /=/ { k = $0; sub(/[[:space:]]*=.*/, "", k); gsub(/^[[:space:]]+/, "", k)
               v = $0; sub(/^[^=]*=[[:space:]]*/, "", v); sub(/[[:space:]]+;.*/, "", v)
               print s "." k "=" v }' "$f"; } > "$out/set/$(flat "$f")"
  i=$((i + 1))
done

# Values: the text after '=' without its comment, each distinct one a file.
n=0
while IFS= read -r v; do
  printf '%s' "$v" > "$out/units/value-$n"
  n=$((n + 1))
done < <(sed -n 's/^[^;#[]*=[[:space:]]*//p' "${inis[@]}" | sed 's/[[:space:]]\{1,\};.*//' |
         LC_ALL=C sort -u)

cp report/report.md "$out/report/report.md"
awk -v dir="$out/report" '/^## / { n++ } { print > (dir "/part-" n ".md") }' report/report.md

cp report/claims.ini "$out/claims/claims.ini"
awk -v dir="$out/claims" '/^\[/ { n++ } n { print > (dir "/claim-" n ".ini") }' report/claims.ini

cp fuzz/seeds/json/*.json "$out/json/"
cp fuzz/seeds/studytab/*.csv "$out/studytab/"
cp "$(ls -S figures/*.png | tail -n 1)" fuzz/seeds/png/*.png "$out/png/"
for f in figures/*.csv; do head -n 40 "$f" > "$out/csv/$(basename "$f")"; done

for t in "${targets[@]}"; do
  [ -d "fuzz/regressions/$t" ] && cp fuzz/regressions/"$t"/* "$out/$t/" 2>/dev/null
done
exit 0
