// swarmbt: behaviour-tree controllers for robot swarms. The program is app/program.h's
// runProgram; each subcommand lives in its own app/cmd_*.cpp.
#include "app/program.h"

int main(int argc, char** argv) { return swarmbt::app::runProgram(argc, argv); }
