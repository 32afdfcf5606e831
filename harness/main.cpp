#include "harness/commands.hpp"

int main(int argc, char** argv) { return harness::runCli(argc, argv); }
