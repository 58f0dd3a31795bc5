#!/bin/sh
# The exported C controller compiles as strict C99 with gcc and clang, its header compiles
# as C++, and a driver (c_controller_driver.c) runs clean under ASan and UBSan.
# Usage: c_controller_compile_test.sh GENERATED_DIR DRIVER.c WORK_DIR
# GENERATED_DIR holds the exports `nina` (rig, 1 joint) and `nina_arm` (2 joints).
set -eu
generated=$1
driver=$2
work=$3
mkdir -p "$work"
strict="-std=c99 -Wall -Wextra -Werror -pedantic -Wshadow -Wconversion -Wstrict-prototypes -Wmissing-prototypes"
for cc in gcc clang; do
  for export in nina nina_arm; do
    src="$generated/$export/ninatune_controller.c"
    echo "== $cc: $export"
    $cc $strict -O2 -c "$src" -o "$work/$cc-$export.o"
    $cc $strict -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all \
        -fno-omit-frame-pointer -I"$generated/$export" "$driver" "$src" \
        -o "$work/$cc-$export-sanitized" -lm
    ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1 \
        "$work/$cc-$export-sanitized"
  done
done
# The header is usable from C++ (extern "C").
printf '#include "ninatune_controller.h"\nint main() { return nina_state_size() > 0 ? 0 : 1; }\n' \
    > "$work/from_cpp.cc"
g++ -std=c++17 -Wall -Wextra -Werror -pedantic -I"$generated/nina" "$work/from_cpp.cc" \
    "$work/gcc-nina.o" -o "$work/from_cpp" -lm
"$work/from_cpp"
echo "all compiled and ran clean"
