// The ffconform command. Subcommands are wired in tools/cli.cpp.
int ff_main(int argc, char** argv);
int main(int argc, char** argv) { return ff_main(argc, argv); }
