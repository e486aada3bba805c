file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE ShapeTF::ShapeTF)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE SHAPETF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             SHAPETF_DATA_DIR="${SHAPETF_DATA_DIR}")
endforeach()

# The ShapeTF side of the peer benchmark against VTK (bench/peers/run_peers.py; docs/peers.md).
add_executable(peer_shapetf peers/peer_shapetf.cpp peers/PeerScene.cpp)
target_link_libraries(peer_shapetf PRIVATE ShapeTF::ShapeTF OpenGL::GL)
target_compile_options(peer_shapetf PRIVATE -Wall -Wextra)
if(EXISTS "${CMAKE_SOURCE_DIR}/nodes/SoVolumeRaycaster.h")
  target_compile_definitions(peer_shapetf PRIVATE PEER_HAVE_RAYCASTER=1)
endif()
