#include <cstdio>
int main() { std::puts("moth " MOTH_VERSION); return 0; }
