file(GLOB capi_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(e2edrive SHARED ${capi_srcs})
target_include_directories(e2edrive PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                    PRIVATE "${CMAKE_SOURCE_DIR}")
target_compile_options(e2edrive PRIVATE ${E2E_WARNINGS})
# 1 or 0, never undefined: capi/src/handle_registry.hpp compiles its checks or inline no-ops.
target_compile_definitions(e2edrive PRIVATE E2E_CHECK_HANDLES=$<BOOL:${E2E_CHECK_HANDLES}>)
target_link_libraries(e2edrive PRIVATE e2e_train e2e_eval e2e_data e2e_env e2e_agents e2e_render e2e_world e2e_map e2e_nn e2e_base)
set_target_properties(e2edrive PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Keep the static layers' symbols private even where they come from other archives.
target_link_options(e2edrive PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
