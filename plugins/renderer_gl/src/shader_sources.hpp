#pragma once
// GLSL sources of the renderer (plugins/renderer_gl/shaders/*), embedded at build time.

#include <string_view>

namespace signwright::render::shaders {

std::string_view surfaceVertex();           // surface.vert
std::string_view lifelikeFragment();        // lifelike.frag
std::string_view outlineFillVertex();       // outline_fill.vert
std::string_view outlineFillFragment();     // outline_fill.frag
std::string_view fullscreenVertex();        // fullscreen.vert
std::string_view outlineLinesVertex();      // outline_lines.vert
std::string_view outlineLinesFragment();    // outline_lines.frag
std::string_view outlineResolveFragment();  // outline_resolve.frag
std::string_view wireframeFragment();       // wireframe.frag

}  // namespace signwright::render::shaders
