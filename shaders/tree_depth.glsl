// Prepended to tree.vert for the shadow pass (render/tree_renderer.cpp) in place of
// lit_surface.glsl: the trees' depth as the sun sees them, with nothing lit and no texture bound.
#define TREE_DEPTH_PASS
