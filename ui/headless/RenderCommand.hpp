#pragma once
// `render (SESSION | RESULT_DIR) --out FILE.png [--width W --height H --view NAME
//          --field cp|h|speed --step N --range MIN MAX]`: one picture of the tank, no display.
// Kept as a function so that sailtank-render and sailtank-cli share it; argv[0] is the command
// name. Returns the exit status (0 written, 2 usage error, 1 failure) after printing the reason.
namespace sailtank {

int runRenderCommand(int argc, char** argv);

}  // namespace sailtank
