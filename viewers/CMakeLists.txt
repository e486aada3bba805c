# The `shapetf` command: one file per subcommand, dispatched by main.cpp.
file(GLOB shapetf_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shapetf/*.cpp")
add_executable(shapetf ${shapetf_cli_sources})
target_link_libraries(shapetf PRIVATE ShapeTF::ShapeTF)
target_compile_options(shapetf PRIVATE -Wall -Wextra)
install(TARGETS shapetf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
