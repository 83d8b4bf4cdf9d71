// A shared library without the imanav entry symbols.
extern "C" int not_an_imanav_plugin() { return 42; }
