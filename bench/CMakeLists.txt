file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE ShapeTF::ShapeTF)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE SHAPETF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             SHAPETF_DATA_DIR="${SHAPETF_DATA_DIR}")
endforeach()
