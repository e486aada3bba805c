# The `shapetf` command: one file per subcommand, dispatched by main.cpp.
file(GLOB shapetf_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shapetf/*.cpp")
add_executable(shapetf ${shapetf_cli_sources})
target_link_libraries(shapetf PRIVATE ShapeTF::ShapeTF)
target_compile_options(shapetf PRIVATE -Wall -Wextra)
install(TARGETS shapetf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `shapetf-view`: the SoQt application (docs/app.md).
find_package(SoQt REQUIRED)
find_package(Qt5 REQUIRED COMPONENTS Widgets OpenGL)
file(GLOB shapetf_view_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shapetf-view/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/shapetf-view/*.h")
add_executable(shapetf-view ${shapetf_view_sources})
set_target_properties(shapetf-view PROPERTIES AUTOMOC ON)
target_link_libraries(shapetf-view PRIVATE ShapeTF::ShapeTF SoQt::SoQt Qt5::Widgets Qt5::OpenGL)
target_compile_options(shapetf-view PRIVATE -Wall -Wextra)
target_compile_definitions(shapetf-view PRIVATE
  SHAPETF_VIEW_SOURCE_NETWORKS="${CMAKE_SOURCE_DIR}/iv/networks"
  SHAPETF_VIEW_INSTALLED_NETWORKS="${CMAKE_INSTALL_FULL_DATADIR}/ShapeTF/iv/networks")
install(TARGETS shapetf-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
