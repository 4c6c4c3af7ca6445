#version 330 core
// Depth only: the framebuffer has no colour attachment.
void main() {}
