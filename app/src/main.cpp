// b747sim: the thin command line over the b747_app library.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App cli{"b747sim: fault-tolerant flight control benchmark on a nonlinear Boeing 747"};
  CLI11_PARSE(cli, argc, argv);
  return 0;
}
