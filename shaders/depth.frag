// Depth only: the framebuffer has no colour attachment.
void main() {}
