#version 450
// {{header}}
// Edge pass, vertex stage: one triangle that covers the screen (draw 3 vertices, no vertex
// buffer). Interface: docs/shader-interface.md, "Edge pass".

void main() {
	// Vertex 0, 1, 2 -> (-1, -1), (3, -1), (-1, 3): the triangle contains the whole [-1, 1] square.
	vec2 corner = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
	gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
