#!/usr/bin/env bash
# Golden outputs: compares the SHA-256 of a run's outputs with tests/teleop/golden/sha256.txt.
# A refactor must leave every hash as it is; a change that moves results updates the table in a
# commit that says which results changed and why:
#   cd build && PCAVR_GOLDEN_UPDATE=1 ctest -R '^golden\.' -j1
#
# usage: check_outputs.sh run PCAVR SCENARIO.yaml SOURCE WORKDIR
#          runs the scenario with cloud.source=SOURCE (scene | kinect) and checks its
#          trajectory.csv and metrics.json
#        check_outputs.sh file KEY FILE
#          checks one file written elsewhere (the quick study's summary.csv)
set -euo pipefail
table="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/sha256.txt"
status=0

compare() {  # compare KEY FILE
  local key="$1" file="$2" got want
  got="$(sha256sum "$file" | cut -d' ' -f1)"
  if [ -n "${PCAVR_GOLDEN_UPDATE:-}" ]; then
    { grep -v -F "$key " "$table" 2>/dev/null || true; echo "$key $got"; } | sort > "$table.tmp"
    mv "$table.tmp" "$table"
    echo "golden: $key updated"
    return
  fi
  want="$(awk -v k="$key" '$1 == k { print $2 }' "$table")"
  if [ -z "$want" ]; then
    echo "golden: no hash for $key in $table" >&2
    status=1
  elif [ "$got" != "$want" ]; then
    echo "golden: $key changed: sha256 $got, expected $want ($file)" >&2
    status=1
  else
    echo "golden: $key identical"
  fi
}

case "${1:-}" in
  run)
    exe="$2" scenario="$3" source="$4" work="$5"
    name="$(basename "$scenario" .yaml).$source"
    rm -rf "$work/$name"
    "$exe" run "$scenario" --out "$work/$name" --no-plots --set "cloud.source=$source" >/dev/null
    for f in trajectory.csv metrics.json; do compare "$name/$f" "$work/$name/$f"; done
    ;;
  file) compare "$2" "$3" ;;
  *) echo "usage: check_outputs.sh run PCAVR SCENARIO SOURCE WORKDIR | file KEY FILE" >&2; exit 2 ;;
esac
exit "$status"
