#version 330 core
// Blinn-Phong with a key light above-left of the camera and a soft fill, two-sided so that a
// membrane seen from inside (a cut or a fold) is still lit.
in vec3 eye_position;
in vec3 eye_normal;
in vec4 vertex_colour;
uniform vec4 flat_colour;   // alpha > 0: draw this colour unlit (wireframe pass)
out vec4 frag_colour;
void main() {
  if (flat_colour.a > 0.0) {
    frag_colour = flat_colour;
    return;
  }
  vec3 n = normalize(eye_normal);
  vec3 v = normalize(-eye_position);
  if (dot(n, v) < 0.0) n = -n;
  vec3 key = normalize(vec3(-0.4, 0.7, 0.6));
  vec3 fill = normalize(vec3(0.5, -0.2, 0.8));
  float diffuse = 0.70 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, fill), 0.0);
  float specular = 0.25 * pow(max(dot(n, normalize(key + v)), 0.0), 40.0);
  vec3 c = vertex_colour.rgb * (0.22 + diffuse) + vec3(specular);
  frag_colour = vec4(c, vertex_colour.a);
}
