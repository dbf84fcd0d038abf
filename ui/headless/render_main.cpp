// sailtank-render: the headless renderer until `sailtank-cli render` carries it.
#include "ui/headless/RenderCommand.hpp"

int main(int argc, char** argv) { return sailtank::runRenderCommand(argc, argv); }
