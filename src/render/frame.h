// Per-frame GL state that is not any one object's: viewport, clearing, reading the frame back.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sky {

void beginFrame(const glm::ivec2& framebuffer, const glm::vec3& clearColour);
// "renderer / version" as the GL driver names itself.
std::string glRendererName();
// The default framebuffer as RGBA, rows bottom-up.
std::vector<unsigned char> readFrame(const glm::ivec2& framebuffer);

}  // namespace sky
