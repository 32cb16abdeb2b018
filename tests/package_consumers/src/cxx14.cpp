// Compiled with -std=c++14 by the test cxx17_required:<header>: must stop at one #error.
#include CAPILLARY_TEST_HEADER
int main() { return 0; }
