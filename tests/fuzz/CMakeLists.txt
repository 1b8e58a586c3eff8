# libFuzzer targets, built with clang when -DE2E_FUZZ=ON:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DE2E_FUZZ=ON -DE2E_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target fuzz_opendrive
#   ./build-fuzz/tests/fuzz/fuzz_opendrive -dict=tests/fuzz/opendrive.dict fuzz-corpus/opendrive \
#       tests/data/map ../shared/maps
# The code under test is instrumented too, so that coverage guides the fuzzer into it.
set(E2E_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                   -fno-omit-frame-pointer)
set(E2E_FUZZ_LIB_FLAGS -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
foreach(lib e2e_base e2e_map)
  target_compile_options(${lib} PRIVATE ${E2E_FUZZ_LIB_FLAGS})
endforeach()

add_executable(fuzz_opendrive fuzz_opendrive.cpp)
target_compile_options(fuzz_opendrive PRIVATE ${E2E_FUZZ_FLAGS})
target_link_options(fuzz_opendrive PRIVATE ${E2E_FUZZ_FLAGS})
target_link_libraries(fuzz_opendrive PRIVATE e2e_map)
