// CVODE on y' = -y, y(0) = 1, to t = 1 (docs/errors.md, "Sanitizer suite").
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
static int f(sunrealtype t, N_Vector y, N_Vector yd, void* u) { NV_Ith_S(yd,0) = -NV_Ith_S(y,0); return 0; }
double solve(void) {
  SUNContext ctx; SUNContext_Create(NULL, &ctx);
  N_Vector y = N_VNew_Serial(1, ctx); NV_Ith_S(y,0) = 1.0;
  void* mem = CVodeCreate(CV_ADAMS, ctx); CVodeInit(mem, f, 0.0, y); CVodeSStolerances(mem, 1e-8, 1e-10);
  SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(y, 0, ctx); CVodeSetNonlinearSolver(mem, nls);
  double t; CVode(mem, 1.0, y, &t, CV_NORMAL); double r = NV_Ith_S(y,0);
  CVodeFree(&mem); SUNNonlinSolFree(nls); N_VDestroy(y); SUNContext_Free(&ctx); return r;
}
