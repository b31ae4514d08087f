# libFuzzer programs, one per text parser. Build in a separate folder with clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DDRIFTSTRIP_BUILD_FUZZERS=ON \
#         -DDRIFTSTRIP_BUILD_TESTS=OFF -DDRIFTSTRIP_BUILD_BENCH=OFF
#   ninja -C build-fuzz fuzz_offsets fuzz_contour fuzz_mgf fuzz_case_file
# and run e.g. build-fuzz/tests/fuzz/fuzz_offsets -runs=1000000 tests/fuzz/corpus/offsets (docs/robustness.md).
foreach(t offsets contour mgf case_file)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${t} PRIVATE driftstrip_case geometry_core)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
