add_library(clothsim_cli_lib STATIC data_paths.cpp headless_runner.cpp)
target_include_directories(clothsim_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clothsim_cli_lib PUBLIC clothsim_core PRIVATE clothsim_options nlohmann_json::nlohmann_json)
target_compile_definitions(clothsim_cli_lib PRIVATE
  CLOTHSIM_INSTALLED_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/clothsim")

add_executable(clothsim main.cpp)
target_link_libraries(clothsim PRIVATE clothsim_cli_lib clothsim_options CLI11::CLI11)
if(TARGET clothsim_viewer)
  target_link_libraries(clothsim PRIVATE clothsim_viewer)
  target_compile_definitions(clothsim PRIVATE CLOTHSIM_HAS_VIEWER)
  add_dependencies(clothsim clothsim_textures)
endif()
# The binary sits at the top of the build tree, beside the copied scene/ and shaders/.
set_target_properties(clothsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(clothsim clothsim_data)
