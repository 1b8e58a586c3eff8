# libFuzzer targets, built with clang when -DE2E_FUZZ=ON; `./e2e fuzz [TARGET] --seconds S` builds
# and runs them (scripts/fuzz), seeded from corpus/<target>/ with <target>.dict where there is one:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DE2E_FUZZ=ON -DE2E_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target fuzz_opendrive
# The code under test is instrumented too, so that coverage guides the fuzzer into it.
set(E2E_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                   -fno-omit-frame-pointer)
set(E2E_FUZZ_LIB_FLAGS -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# e2e_nn whole: a checkpoint's or an .npz's weights are read into a Model built from a spec.
foreach(lib e2e_base e2e_map e2e_nn)
  target_compile_options(${lib} PRIVATE ${E2E_FUZZ_LIB_FLAGS})
endforeach()

# The readers of the nn and data layers, built alone from their sources: the fuzzers need neither
# the kernels nor the world, renderer and environment that e2e_data links, which would take most
# of the fuzz build's time on two cores.
add_library(e2e_fuzz_nn_io STATIC ${CMAKE_SOURCE_DIR}/core/nn/io/npy_format.cpp
                                  ${CMAKE_SOURCE_DIR}/core/nn/io/zip_store.cpp)
target_link_libraries(e2e_fuzz_nn_io PUBLIC e2e_base)
add_library(e2e_fuzz_data_readers STATIC
  ${CMAKE_SOURCE_DIR}/core/data/augmentation.cpp ${CMAKE_SOURCE_DIR}/core/data/episode_meta.cpp
  ${CMAKE_SOURCE_DIR}/core/data/json_text.cpp ${CMAKE_SOURCE_DIR}/core/data/log_row.cpp
  ${CMAKE_SOURCE_DIR}/core/data/recording.cpp ${CMAKE_SOURCE_DIR}/core/data/recording_layout.cpp
  ${CMAKE_SOURCE_DIR}/core/data/training_index.cpp ${CMAKE_SOURCE_DIR}/core/data/training_set.cpp)
target_link_libraries(e2e_fuzz_data_readers PUBLIC e2e_base Eigen3::Eigen opencv_core opencv_imgproc
                                                   OpenMP::OpenMP_CXX)
# A run's state (train.json, history.csv) is read by these two files and the JSON parser.
add_library(e2e_fuzz_train_readers STATIC ${CMAKE_SOURCE_DIR}/core/train/run_state.cpp
                                          ${CMAKE_SOURCE_DIR}/core/train/history_csv.cpp
                                          ${CMAKE_SOURCE_DIR}/core/data/json_text.cpp)
target_link_libraries(e2e_fuzz_train_readers PUBLIC e2e_base)
foreach(lib e2e_fuzz_nn_io e2e_fuzz_data_readers e2e_fuzz_train_readers)
  target_compile_options(${lib} PRIVATE ${E2E_WARNINGS} ${E2E_FUZZ_LIB_FLAGS})
endforeach()

# e2e_fuzz_target(name library): tests/fuzz/<name>.cpp linked against the reader's library.
function(e2e_fuzz_target name lib)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${E2E_WARNINGS} ${E2E_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${E2E_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${lib})
endfunction()

e2e_fuzz_target(fuzz_opendrive e2e_map)
e2e_fuzz_target(fuzz_npy e2e_fuzz_nn_io)
e2e_fuzz_target(fuzz_zip e2e_fuzz_nn_io)
e2e_fuzz_target(fuzz_json e2e_fuzz_data_readers)
e2e_fuzz_target(fuzz_log_row e2e_fuzz_data_readers)
e2e_fuzz_target(fuzz_training_index e2e_fuzz_data_readers)
e2e_fuzz_target(fuzz_dataset e2e_fuzz_data_readers)
e2e_fuzz_target(fuzz_set_json e2e_fuzz_data_readers)
e2e_fuzz_target(fuzz_checkpoint e2e_nn)
e2e_fuzz_target(fuzz_npz_weights e2e_nn)
e2e_fuzz_target(fuzz_run_state e2e_fuzz_train_readers)

# Writes the seeds of the checkpoint and npz_weights targets with the project's own writers
# (encode_checkpoint, encode_npz_weights) from the models in nn_fuzz_models.hpp:
#   cmake --build build-fuzz --target write_nn_seeds && build-fuzz/tests/fuzz/write_nn_seeds tests/fuzz/corpus
add_executable(write_nn_seeds write_nn_seeds.cpp)
target_compile_options(write_nn_seeds PRIVATE ${E2E_WARNINGS} -fsanitize=address,undefined)
target_link_options(write_nn_seeds PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(write_nn_seeds PRIVATE e2e_nn)
