#pragma once
// The GLSL files of shaders/: embedded into the binary at build time (shaders/embed_shaders.cmake
// generates embedded_shader), or read from $HANDRIG_SHADER_DIR when it is set, to try edits
// without rebuilding.
#include <optional>
#include <string>
#include <string_view>

namespace handrig::render {

/// The text of shader file `name` (e.g. "skin.frag") as embedded at build time; nullopt when
/// there is no such file. Defined in the generated embedded_shaders.cpp.
std::optional<std::string_view> embedded_shader(std::string_view name);

/// The text of shader file `name`: from $HANDRIG_SHADER_DIR/name when the variable is set, else
/// embedded. Throws GlError naming the file (and the folder) when it is missing.
std::string shader_source(const std::string& name);

}  // namespace handrig::render
