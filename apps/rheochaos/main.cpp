#include "cli_support.hpp"

int main(int argc, char** argv) { return rheochaos::cli::run_cli(argc, argv); }
