#include "experiments/cli.h"

int main(int argc, char** argv) { return gin::experiments::run_cli(argc, argv); }
