#include "tt.h"
int main(void) { return 0; }
