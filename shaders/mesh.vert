#version 330 core
// Membrane and marker: world-space positions and normals with a colour per vertex.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 view;
uniform mat4 projection;
out vec3 eye_position;
out vec3 eye_normal;
out vec4 vertex_colour;
void main() {
  vec4 p = view * vec4(position, 1.0);
  eye_position = p.xyz;
  eye_normal = mat3(view) * normal;  // the view matrix is a rotation plus a translation
  vertex_colour = colour;
  gl_Position = projection * p;
}
