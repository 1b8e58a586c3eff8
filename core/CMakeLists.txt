# One static library per layer; a layer links only the layers below it (DESIGN.md), so an upward
# include fails at link time instead of creeping in.
# e2e_layer(name [INCLUDES dirs...] [DEPS libs...])
function(e2e_layer name)
  cmake_parse_arguments(L "" "" "INCLUDES;DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(NOT srcs)  # a header-only layer so far
    add_library(e2e_${name} INTERFACE)
    target_include_directories(e2e_${name} INTERFACE "${CMAKE_SOURCE_DIR}")
    target_include_directories(e2e_${name} SYSTEM INTERFACE ${L_INCLUDES})
    target_link_libraries(e2e_${name} INTERFACE ${L_DEPS})
    return()
  endif()
  add_library(e2e_${name} STATIC ${srcs})
  target_include_directories(e2e_${name} PUBLIC "${CMAKE_SOURCE_DIR}")
  target_compile_options(e2e_${name} PRIVATE ${E2E_WARNINGS})
  target_include_directories(e2e_${name} SYSTEM PUBLIC ${L_INCLUDES})
  target_link_libraries(e2e_${name} PUBLIC ${L_DEPS})
endfunction()

e2e_layer(base DEPS PkgConfig::LIBDEFLATE)
e2e_layer(map DEPS e2e_base pugixml::pugixml Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs)
e2e_layer(nn DEPS e2e_base Eigen3::Eigen OpenMP::OpenMP_CXX)
# The nn kernels pick an instruction set at run time; only these files are built for one.
set_source_files_properties(nn/kernels/gemm_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(nn/kernels/gemm_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512bw;-mavx512dq;-mfma")
e2e_layer(world INCLUDES ${BULLET_INCLUDE_DIRS} DEPS e2e_map ${BULLET_LIBRARIES})
e2e_layer(render DEPS e2e_world OpenGL::EGL OpenGL::OpenGL)
e2e_layer(agents DEPS e2e_world e2e_nn)
e2e_layer(env DEPS e2e_agents e2e_render)
e2e_layer(data DEPS e2e_env opencv_imgcodecs OpenMP::OpenMP_CXX)
e2e_layer(eval DEPS e2e_env e2e_data opencv_videoio)
e2e_layer(train DEPS e2e_nn e2e_data)
