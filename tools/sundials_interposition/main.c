// Prints y(1) from cvode_decay.c; see run.sh.
#include <stdio.h>
double solve(void);
int main(void) { printf("y(1) = %.9f (exp(-1) = 0.367879441)\n", solve()); return 0; }
