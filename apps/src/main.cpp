#include <cstdio>
int main() { std::puts("dmsnav: not built yet"); return 1; }
