find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per layer, from every tests/<layer>/*_test.cpp. Tests of core link the layer's
# static library; tests of the C ABI link the shared library like a user would.
function(e2e_test_layer layer)
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp")
  if(NOT srcs)
    return()
  endif()
  add_executable(e2e_${layer}_tests ${srcs})
  target_compile_options(e2e_${layer}_tests PRIVATE ${E2E_WARNINGS})
  target_include_directories(e2e_${layer}_tests PRIVATE "${CMAKE_SOURCE_DIR}")
  target_compile_definitions(e2e_${layer}_tests PRIVATE
    E2E_SHARED_MAPS_DIR="${E2E_SHARED_MAPS_DIR}"
    E2E_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(e2e_${layer}_tests PRIVATE ${ARGN} GTest::gtest_main)
  gtest_discover_tests(e2e_${layer}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
endfunction()

e2e_test_layer(base e2e_base OpenMP::OpenMP_CXX)  # OpenMP: first_exception_test's region
e2e_test_layer(map e2e_map)
e2e_test_layer(nn e2e_nn)
e2e_test_layer(world e2e_world)
e2e_test_layer(render e2e_render)
e2e_test_layer(agents e2e_agents)
e2e_test_layer(env e2e_env)
e2e_test_layer(dataset e2e_data)
e2e_test_layer(eval e2e_eval)
e2e_test_layer(train e2e_train)
e2e_test_layer(capi e2edrive)
# The library's setting, so that capi/handle_checks_test.cpp skips where the checks are compiled out.
target_compile_definitions(e2e_capi_tests PRIVATE E2E_CHECK_HANDLES=$<BOOL:${E2E_CHECK_HANDLES}>)

# The public header must compile as strict C99 and link against the library alone.
add_executable(e2e_c99_header_test capi/c99_header_test.c)
set_target_properties(e2e_c99_header_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(e2e_c99_header_test PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(e2e_c99_header_test PRIVATE e2edrive)
add_test(NAME c99_header COMMAND e2e_c99_header_test)
set_tests_properties(c99_header PROPERTIES LABELS capi)
