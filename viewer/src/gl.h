#pragma once
// The one GL include of the viewer: desktop OpenGL 3.3 core through libepoxy,
// or OpenGL ES 3.0 (WebGL 2) in the browser build. The code uses what both
// have; the few calls only one has go through the helpers below.
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <epoxy/gl.h>
#endif

namespace clothsim {

// The first lines of every shader (shader_program.cpp): its GLSL version, and
// on GLES the default precisions, which the desktop has fixed.
#ifdef __EMSCRIPTEN__
inline constexpr const char* glsl_preamble =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "precision highp sampler2D;\n"
    "precision highp samplerCube;\n"
    "precision highp sampler2DShadow;\n";
inline constexpr const char* imgui_glsl_version = "#version 300 es";
#else
inline constexpr const char* glsl_preamble = "#version 330 core\n";
inline constexpr const char* imgui_glsl_version = "#version 330 core";
#endif

// Multisampling and seamless cube-map filtering: switches on the desktop,
// always on (the context's antialias, the GLES 3 rule) in WebGL 2.
inline void enable_desktop_only_features() {
#ifndef __EMSCRIPTEN__
  glEnable(GL_MULTISAMPLE);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
#endif
}

}  // namespace clothsim
