// The display pass of a frame with stars: the linear light of the sky and the stars (a float target
// u_pad pixels wider on every side) through the display transform (colour.glsl: display_encode).

#if defined VERTEX_SHADER
#include "fullscreen.glsl"

#elif defined FRAGMENT_SHADER
#include "colour.glsl"
uniform sampler2D u_linear;
uniform int u_pad;
uniform float u_display_scale;   // exposure × display gain
out vec4 frag_color;
void main() {
    frag_color = vec4(display_encode(texelFetch(u_linear, ivec2(gl_FragCoord.xy) + u_pad, 0).rgb, u_display_scale), 1.0);
}
#endif
