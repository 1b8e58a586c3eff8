# One static library per layer; a layer links only the layers below it (DESIGN.md), so an upward
# include fails at link time instead of creeping in.
function(e2e_layer name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(NOT srcs)  # a header-only layer so far
    add_library(e2e_${name} INTERFACE)
    target_include_directories(e2e_${name} INTERFACE "${CMAKE_SOURCE_DIR}")
    target_link_libraries(e2e_${name} INTERFACE ${ARGN})
    return()
  endif()
  add_library(e2e_${name} STATIC ${srcs})
  target_include_directories(e2e_${name} PUBLIC "${CMAKE_SOURCE_DIR}")
  target_compile_options(e2e_${name} PRIVATE ${E2E_WARNINGS})
  target_link_libraries(e2e_${name} PUBLIC ${ARGN})
endfunction()

e2e_layer(base)
e2e_layer(map e2e_base pugixml::pugixml Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs)
e2e_layer(nn e2e_base Eigen3::Eigen OpenMP::OpenMP_CXX)
