#!/usr/bin/env bash
# Fuzzes Core's file parsers (Testing/Fuzz/FuzzReaders.cpp) with libFuzzer under
# AddressSanitizer and UndefinedBehaviorSanitizer, SECONDS per format (default 300):
#
#   ./scripts/fuzz.sh [SECONDS] [off ply pwn cla gdm]
#
# Needs clang (Debian: clang, which brings libFuzzer); not part of the test command.
# Builds into ${SURFELKIT_FUZZ_BUILD:-build-fuzz}. The mesh and point formats start from
# the files of Testing/Data and, when fetched, build/cgal-data; CLA and GDM from a small
# file written below. Each format keeps its corpus between runs; a failing input lands
# in build-fuzz/FORMAT/ (crash-*, leak-*, oom-*, timeout-*) and the script exits 1.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${SURFELKIT_FUZZ_BUILD:-$top/build-fuzz}
seconds=${1:-300}
(($# > 0)) && shift
(($# > 0)) || set -- off ply pwn cla gdm
command -v clang++ > /dev/null || { echo "fuzz.sh: needs clang++ (apt-get install clang)" >&2; exit 2; }

flags=(-std=c++17 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -I "$top/Filters/Core" -I /usr/include/eigen3)
mkdir -p "$out/obj"
# A changed header can change any object: then all are rebuilt.
if [[ ! -e "$out/libcore.a" || -n "$(find "$top/Filters/Core" -name '*.h' -newer "$out/libcore.a")" ]]; then
  rm -f "$out"/obj/*.o
fi
# Core in full, compiled for coverage: the parsers call into common/ and io/.
for source in "$top"/Filters/Core/*/*.cpp; do
  object="$out/obj/$(basename "$(dirname "$source")")_$(basename "$source" .cpp).o"
  if [[ ! "$object" -nt "$source" ]]; then
    echo "$source"
  fi
done | xargs -r -P "$(nproc)" -I{} sh -c \
  'clang++ "$@" -fsanitize=fuzzer-no-link -c "{}" -o "'"$out"'/obj/$(basename "$(dirname "{}")")_$(basename "{}" .cpp).o"' \
  sh "${flags[@]}"
rm -f "$out/libcore.a"
ar rcs "$out/libcore.a" "$out"/obj/*.o

# The seed folders that exist (build/cgal-data only once fetched).
seedDirs=()
for dir in "$top/Testing/Data" "$top/build/cgal-data"; do
  [[ -d "$dir" ]] && seedDirs+=("$dir")
done
status=0
for format in "$@"; do
  case $format in
    off) number=0 patterns=('*.off') ;;
    ply) number=1 patterns=('*.ply') ;;
    pwn) number=2 patterns=('*.xyz' '*.pwn') ;;
    cla) number=3 patterns=() ;;
    gdm) number=4 patterns=() ;;
    *) echo "fuzz.sh: unknown format '$format' (off ply pwn cla gdm)" >&2; exit 2 ;;
  esac
  dir="$out/$format"
  rm -rf "$dir/seeds"
  mkdir -p "$dir/corpus" "$dir/seeds"
  clang++ "${flags[@]}" -fsanitize=fuzzer -DFUZZ_FORMAT=$number "$top/Testing/Fuzz/FuzzReaders.cpp" \
    "$out/libcore.a" -lpthread -o "$dir/fuzz"
  for pattern in "${patterns[@]}"; do
    find "${seedDirs[@]}" -name "$pattern" -size -64k |
      sed -n '1,40p' | xargs -r cp --backup=numbered -t "$dir/seeds"
  done
  case $format in
    cla) printf 'PSB 1\n2 3\n\nround 0 2\n1\n2\n\nflat 0 1\n3\n' > "$dir/seeds/two.cla" ;;
    gdm) printf 'SurfelKit GDM 1\n\002\000\000\000\001\000\000\000\000\000\000\000\000\000\360?\000\000\200?\000\000\000\000' \
      > "$dir/seeds/two.gdm" ;;
  esac
  echo "== $format: $seconds s"
  if ! "$dir/fuzz" "$dir/corpus" "$dir/seeds" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 \
    -malloc_limit_mb=2048 -artifact_prefix="$dir/" -print_final_stats=1 2> "$dir/log.txt"; then
    echo "fuzz.sh: $format failed, see $dir/log.txt and $dir/crash-*" >&2
    status=1
  fi
  grep -E '^Done|peak_rss' "$dir/log.txt" || true
done
exit $status
