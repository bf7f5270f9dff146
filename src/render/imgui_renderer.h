// Draws the ImGui HUD with ImGui's OpenGL3 backend (GL side; the window side is the platform's).
#pragma once

namespace sky {

bool imguiRendererInit();
void imguiRendererNewFrame();
void imguiRendererDraw();  // after ImGui::Render()
void imguiRendererShutdown();

}  // namespace sky
