#!/usr/bin/env bash
# The installed package in use: installs the build tree into a scratch prefix, configures and
# builds examples/consumer (find_package(rubsim), rubsim::rubsim) against it, runs its
# custom_rotor and the in-tree example_custom_rotor for the same time, and compares the two
# result files dataset by dataset and attribute by attribute (h5diff); then the same program
# compiled with g++ and `pkg-config --cflags --libs rubsim` alone.
#
#   test_consumer.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR T_END
set -euo pipefail
build=$1 src=$2 scratch=$3 t_end=$4
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
test -f "$scratch/prefix/lib/cmake/rubsim/rubsimConfig.cmake"
test -f "$scratch/prefix/lib/pkgconfig/rubsim.pc"
test -x "$scratch/prefix/bin/rubsim"
# The package has no way back into the source or build tree.
if grep -rl -e "$src" -e "$build" "$scratch/prefix/lib/cmake" "$scratch/prefix/lib/pkgconfig"; then
  echo "test_consumer: the installed package refers to the source or build tree" >&2
  exit 1
fi
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src/examples/consumer" -B "$scratch/consumer" -G Ninja "${launcher[@]}" \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/consumer" > "$scratch/build.log"
"$scratch/consumer/custom_rotor" "$scratch/consumer.h5" "$t_end" > "$scratch/consumer.txt"
"$build/examples/example_custom_rotor" "$scratch/in_tree.h5" "$t_end" > "$scratch/in_tree.txt"
"$scratch/prefix/bin/rubsim" --version
h5diff -r "$scratch/in_tree.h5" "$scratch/consumer.h5" > "$scratch/h5diff.txt" || {
  echo "test_consumer: the consumer's result differs from the in-tree example's:" >&2
  head -40 "$scratch/h5diff.txt" >&2
  exit 1
}
diff <(grep -v "wall" "$scratch/in_tree.txt" | grep -v "^output:") \
     <(grep -v "wall" "$scratch/consumer.txt" | grep -v "^output:")
export PKG_CONFIG_PATH="$scratch/prefix/lib/pkgconfig"
# shellcheck disable=SC2046
g++ -std=c++17 -O2 "$src/examples/custom_rotor.cpp" $(pkg-config --cflags --libs rubsim) \
    -o "$scratch/custom_rotor_pc"
"$scratch/custom_rotor_pc" "$scratch/pkg_config.h5" "$t_end" > "$scratch/pkg_config.txt"
h5diff -r "$scratch/in_tree.h5" "$scratch/pkg_config.h5" > "$scratch/h5diff_pc.txt" || {
  echo "test_consumer: the pkg-config build's result differs from the in-tree example's:" >&2
  head -40 "$scratch/h5diff_pc.txt" >&2
  exit 1
}
echo "test_consumer: installed; built with find_package and with pkg-config; both give the" \
     "in-tree example's result file"
cat "$scratch/consumer.txt"
