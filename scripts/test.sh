#!/usr/bin/env bash
# The test command (README "Two commands", .ci/run): installs what is missing, builds the Release
# tree and runs the default suite (everything but the labels validation, soak, fuzz and paraview,
# which are run by hand or below), then builds the unit and checkpoint tests with AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan and runs them (any report fails), then the libFuzzer
# targets (scene parser, mesh loader; clang, ASan, UBSan in build-fuzz) for 30 s each from the
# checked-in seeds (a crash or a sanitizer report fails).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build -LE "validation|soak|fuzz|paraview" --output-on-failure --no-tests=error

cmake -S . -B build-asan -DISPH_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build-asan -j2 --target unit_tests geom_tests seeding_tests scene_case_tests
# Full stacks, so that the suppressions (leaks inside assimp, OSMesa, Open MPI) match; Open MPI's
# plugins stay loaded, so that their frames have names.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0:malloc_context_size=40
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export OMPI_MCA_mca_base_component_disable_dlclose=1
# The oscillating plate (5 periods, 4 min in Release) is left to the Release suite.
build-asan/tests/unit_tests --gtest_filter='-*Validation*:Elastic.OscillatingPlateFivePeriods' --gtest_brief=1
build-asan/tests/geom_tests --gtest_brief=1
build-asan/tests/seeding_tests --gtest_brief=1
build-asan/tests/scene_case_tests --gtest_filter='Checkpoint.*:BlowUpWatch.*' --gtest_brief=1
./scripts/fuzz.sh 30
echo "test.sh: the default suite, the sanitizer build's tests and the fuzz targets pass"
