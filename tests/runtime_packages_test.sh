#!/usr/bin/env bash
# deploy/runtime-packages.txt, with the dependencies apt installs with it, covers every
# shared library the executables link (ldd, then dpkg -S for the package owning each).
# Prints the closure's installed size: the runtime image's size, less debian:12-slim's.
# Usage: runtime_packages_test.sh BIN_DIR [--without PACKAGE], from the repository root;
# --without drops one package from the list, the test's negative control.
set -euo pipefail
bin=$1
list=deploy/runtime-packages.txt
[ -z "${2:-}" ] || [ "$2" = --without ] || { echo "usage: runtime_packages_test.sh BIN_DIR [--without PACKAGE]" >&2; exit 2; }
without=${3:-}
executables=("$bin/lsnav" "$bin/lsnav-actor" "$bin/lsnav-learner" "$(command -v fast-discovery-server)")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# The packages apt would install: the list and, recursively, the installed packages that
# satisfy their Depends and Pre-Depends (every installed alternative; a virtual package
# by its installed providers). One dpkg-query dump, closed over in awk.
dpkg-query -W -f='${Package}\t${db:Status-Status}\t${Depends}, ${Pre-Depends}\t${Provides}\t${Installed-Size}\n' \
  >"$scratch/db"
grep -v '^#' "$list" | grep -v '^$' | { grep -vx "${without:-}" || true; } >"$scratch/wanted"
awk -F'\t' '
  function strip(s) { sub(/^ +/, "", s); sub(/[ :(].*$/, "", s); return s }
  NR == FNR {
    if ($2 != "installed") next
    installed[$1] = 1; deps[$1] = $3; size[$1] = $5
    n = split($4, provides, ","); for (i = 1; i <= n; i++) { v = strip(provides[i]); if (v != "") providers[v] = providers[v] " " $1 }
    next
  }
  { queue[++tail] = $1 }
  END {
    for (head = 1; head <= tail; head++) {
      p = queue[head]
      if (p in seen) continue
      seen[p] = 1
      if (!(p in installed)) { n = split(providers[p], alt, " "); for (i = 1; i <= n; i++) queue[++tail] = alt[i]; continue }
      closure[p] = 1; kib += size[p]
      n = split(deps[p], items, ",")
      for (i = 1; i <= n; i++) { m = split(items[i], alt, "|"); for (j = 1; j <= m; j++) { a = strip(alt[j]); if (a != "") queue[++tail] = a } }
    }
    for (p in closure) print p > "/dev/stdout"
    print kib > "/dev/stderr"
  }' "$scratch/db" "$scratch/wanted" >"$scratch/closure" 2>"$scratch/kib"

for exe in "${executables[@]}"; do
  linked=$(ldd "$exe")
  if grep -q "not found" <<<"$linked"; then
    echo "runtime packages: FAIL: $exe has unresolved libraries: $(grep "not found" <<<"$linked" | tr '\n' ' ')" >&2
    exit 1
  fi
  awk -v exe="$(basename "$exe")" '/=> \//{print $3 "\t" exe}' <<<"$linked"
done | sort -u >"$scratch/libs"
# The owning package of each library, by its real path (Debian 12 has merged /usr, and
# dpkg knows some files by their /lib path): one dpkg -S for all, one more for the rest.
awk -F'\t' '!seen[$1]++ {print $1}' "$scratch/libs" | xargs readlink -f | sort -u >"$scratch/real"
{ xargs dpkg -S <"$scratch/real" 2>/dev/null || true; } >"$scratch/owners"
comm -23 "$scratch/real" <(sed 's/^[^:]*: //' "$scratch/owners" | sort -u) | sed 's|^/usr||' |
  { xargs -r dpkg -S 2>/dev/null || true; } >>"$scratch/owners"
missing=()
while read -r real; do
  owner=$(awk -v f="$real" -v g="${real#/usr}" -F': ' '$2 == f || $2 == g {sub(/:.*/, "", $1); print $1; exit}' "$scratch/owners")
  if [ -z "$owner" ]; then
    missing+=("$real (no package owns it)")
  elif ! grep -qx "$owner" "$scratch/closure"; then
    missing+=("$real ($owner)")
  fi
done <"$scratch/real"
if [ ${#missing[@]} -gt 0 ]; then
  echo "runtime packages: FAIL: not covered by $list${without:+ without $without}:" >&2
  printf '  %s\n' "${missing[@]}" >&2
  exit 1
fi
echo "runtime packages: PASS ($(wc -l <"$scratch/wanted") listed, $(wc -l <"$scratch/closure") with their dependencies," \
     "$(wc -l <"$scratch/real") libraries, about $(($(cat "$scratch/kib") / 1024)) MiB installed)"
