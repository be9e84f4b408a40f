#version 330 core
// Line segments in world space; the geometry shader widens them to quads.
layout(location = 0) in vec3 position;
uniform mat4 view;
uniform mat4 projection;
void main() { gl_Position = projection * view * vec4(position, 1.0); }
