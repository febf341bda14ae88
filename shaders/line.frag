in vec4 ribbonColor;
out vec4 fragColor;

void main() { fragColor = ribbonColor; }
