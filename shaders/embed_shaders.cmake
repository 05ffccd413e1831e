# Embeds the shader files into a C++ source: cmake -DSHADER_DIR=... -DOUTPUT=... -P embed_shaders.cmake
# Each file becomes a raw string literal in a table looked up by file name (render/shader_sources.h).
file(GLOB files RELATIVE ${SHADER_DIR} ${SHADER_DIR}/*.glsl ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.geom ${SHADER_DIR}/*.frag)
list(SORT files)
set(entries "")
foreach(name ${files})
  file(READ ${SHADER_DIR}/${name} text)
  string(FIND "${text}" ")glsl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${name} contains the raw-string delimiter )glsl\"")
  endif()
  string(APPEND entries "    {\"${name}\", R\"glsl(${text})glsl\"},\n")
endforeach()
set(content "// Generated from shaders/ by shaders/embed_shaders.cmake at build time: do not edit.
#include \"render/shader_sources.h\"

namespace handrig::render {
namespace {

struct EmbeddedShader {
  std::string_view name;
  std::string_view text;
};

constexpr EmbeddedShader kShaders[] = {
${entries}};

}  // namespace

std::optional<std::string_view> embedded_shader(std::string_view name) {
  for (const auto& s : kShaders)
    if (s.name == name) return s.text;
  return std::nullopt;
}

}  // namespace handrig::render
")
# Rewrite only on change, so that an unrelated reconfigure does not recompile it.
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
  if(old STREQUAL content)
    return()
  endif()
endif()
file(WRITE ${OUTPUT} "${content}")
