#version 330 core
// Shadow maps: only the depth is written.
void main() {}
