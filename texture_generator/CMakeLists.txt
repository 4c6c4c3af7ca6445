# The viewer's textures are generated at build time (no image files in the
# repository): make_textures writes them into build/textures/, beside the
# copied shaders/, where the binary finds them from its own location.
add_library(clothsim_texture_patterns STATIC texture_patterns.cpp)
target_include_directories(clothsim_texture_patterns PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clothsim_texture_patterns PRIVATE clothsim_options)

add_executable(make_textures make_textures.cpp)
target_link_libraries(make_textures PRIVATE clothsim_texture_patterns clothsim_options PkgConfig::STB)

set(CLOTHSIM_TEXTURE_FILES)
foreach(name fabric_albedo fabric_height sky_px sky_nx sky_py sky_ny sky_pz sky_nz)
  list(APPEND CLOTHSIM_TEXTURE_FILES ${CMAKE_BINARY_DIR}/textures/${name}.png)
endforeach()
add_custom_command(OUTPUT ${CLOTHSIM_TEXTURE_FILES}
  COMMAND make_textures ${CMAKE_BINARY_DIR}/textures
  DEPENDS make_textures
  COMMENT "Generating the viewer's textures in textures/")
add_custom_target(clothsim_textures ALL DEPENDS ${CLOTHSIM_TEXTURE_FILES})
