// Prepended to skin.vert and skin.frag for the skin without wireframe: no geometry shader (costly on
// a CPU rasteriser), the vertex shader feeds the fragment shader directly.
#define SKIN_DIRECT
