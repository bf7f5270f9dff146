#include "render/imgui_renderer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "render/gl.h"

namespace sky {

bool imguiRendererInit() { return ImGui_ImplOpenGL3_Init(SKY_IMGUI_GLSL_VERSION); }
void imguiRendererNewFrame() { ImGui_ImplOpenGL3_NewFrame(); }
void imguiRendererDraw() { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); }
void imguiRendererShutdown() { ImGui_ImplOpenGL3_Shutdown(); }

}  // namespace sky
