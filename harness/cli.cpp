#include <cstdio>
int ff_main(int, char**) { std::fprintf(stderr, "ffconform: not yet built\n"); return 2; }
