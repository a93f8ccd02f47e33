/* A C host for gearpair, compiled against the official FMI 2.0 headers
 * (fmpy/c-code/fmi2Functions.h) and linked directly against libgearpair.so.
 *
 * It also includes gearpair_exports.h, which tests/fmi_c_harness.rs
 * generates from the Rust signatures in src/fmi2/exports.rs: a C compiler
 * rejects a redeclaration whose type differs from the header's
 * ("conflicting types"), so this file fails to compile if any export's
 * signature differs from the standard. Taking the address of all 34
 * functions makes the link fail if one is missing.
 *
 * usage: harness GUID        exit status 0 = every check passed
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "gearpair_exports.h"

_Static_assert(sizeof(fmi2Boolean) == sizeof(int), "fmi2Boolean is int");
_Static_assert(sizeof(fmi2Real) == 8, "fmi2Real is double");
_Static_assert(sizeof(fmi2Status) == sizeof(int), "fmi2Status is an int enum");

static int passed = 0, failed = 0;
static char last_message[4096];
static int messages = 0;

#define CHECK(cond)                                                              \
    do {                                                                         \
        if (cond) {                                                              \
            passed++;                                                            \
        } else {                                                                 \
            failed++;                                                            \
            fprintf(stderr, "%s:%d: check failed: %s (last log: %s)\n", __FILE__, \
                    __LINE__, #cond, last_message);                             \
        }                                                                        \
    } while (0)

/* A real variadic logger, as hosts write it: the message is a format. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)status;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    if (env != (void *)&messages || instance == NULL || category == NULL) {
        fprintf(stderr, "logger: bad componentEnvironment, instance or category\n");
        failed++;
    }
    messages++;
}

/* Every export by address (link-time check that all 34 exist). */
static void *const all_functions[] = {
    (void *)fmi2GetTypesPlatform, (void *)fmi2GetVersion, (void *)fmi2SetDebugLogging,
    (void *)fmi2Instantiate, (void *)fmi2FreeInstance, (void *)fmi2SetupExperiment,
    (void *)fmi2EnterInitializationMode, (void *)fmi2ExitInitializationMode,
    (void *)fmi2Terminate, (void *)fmi2Reset, (void *)fmi2GetReal, (void *)fmi2GetInteger,
    (void *)fmi2GetBoolean, (void *)fmi2GetString, (void *)fmi2SetReal, (void *)fmi2SetInteger,
    (void *)fmi2SetBoolean, (void *)fmi2SetString, (void *)fmi2GetFMUstate,
    (void *)fmi2SetFMUstate, (void *)fmi2FreeFMUstate, (void *)fmi2SerializedFMUstateSize,
    (void *)fmi2SerializeFMUstate, (void *)fmi2DeSerializeFMUstate,
    (void *)fmi2GetDirectionalDerivative, (void *)fmi2SetRealInputDerivatives,
    (void *)fmi2GetRealOutputDerivatives, (void *)fmi2DoStep, (void *)fmi2CancelStep,
    (void *)fmi2GetStatus, (void *)fmi2GetRealStatus, (void *)fmi2GetIntegerStatus,
    (void *)fmi2GetBooleanStatus, (void *)fmi2GetStringStatus,
};

int main(int argc, char **argv) {
    const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, &messages};
    const fmi2ValueReference vr_omega1 = GEARPAIR_VR_omega1, vr_dte = GEARPAIR_VR_dte,
                             vr_pairs = GEARPAIR_VR_toothPairs, vr_t1 = GEARPAIR_VR_T1;
    const double h = 1e-4;
    double t = 0.0, x = 0.0, omega = 0.0, dte = 0.0, t1 = 250.0;
    fmi2Integer pairs = -1;
    fmi2FMUstate state = NULL;
    size_t size = 0, i;
    fmi2Component c;
    int n;

    if (argc != 2) {
        fprintf(stderr, "usage: %s GUID\n", argv[0]);
        return 2;
    }
    CHECK(sizeof all_functions / sizeof all_functions[0] == 34);
    for (i = 0; i < 34; i++) CHECK(all_functions[i] != NULL);
    CHECK(strcmp(fmi2GetVersion(), fmi2Version) == 0);
    CHECK(strcmp(fmi2GetTypesPlatform(), fmi2TypesPlatform) == 0);

    /* A wrong GUID gives NULL and a log message. */
    messages = 0;
    c = fmi2Instantiate("wrong", fmi2CoSimulation, "{not-the-guid}", "file:///tmp", &callbacks,
                        fmi2False, fmi2False);
    CHECK(c == NULL);
    CHECK(messages == 1 && strstr(last_message, "GUID") != NULL);

    c = fmi2Instantiate("c-host", fmi2CoSimulation, argv[1], "file:///tmp", &callbacks,
                        fmi2False, fmi2False);
    CHECK(c != NULL);
    if (c == NULL) goto done;
    CHECK(fmi2DoStep(c, 0.0, h, fmi2True) == fmi2Error); /* before initialization */
    CHECK(strstr(last_message, "expected state") != NULL);
    CHECK(fmi2SetReal(c, &vr_t1, 1, &t1) == fmi2OK);
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK);
    for (n = 0; n < 100; n++) {
        CHECK(fmi2DoStep(c, t, h, fmi2True) <= fmi2Warning);
        t = (n + 1) * h;
    }
    CHECK(fmi2GetReal(c, &vr_omega1, 1, &omega) == fmi2OK && isfinite(omega) && omega > 0.0);
    CHECK(fmi2GetReal(c, &vr_dte, 1, &dte) == fmi2OK && isfinite(dte));
    CHECK(fmi2GetInteger(c, &vr_pairs, 1, &pairs) == fmi2OK && pairs >= 0);
    CHECK(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &x) == fmi2OK && fabs(x - t) < 1e-12);
    CHECK(fmi2GetReal(c, NULL, 1, &x) == fmi2Error); /* NULL with nvr > 0 */
    CHECK(fmi2GetReal(c, NULL, 0, NULL) == fmi2OK);  /* nvr = 0 */
    CHECK(fmi2DoStep(c, t, -h, fmi2True) == fmi2Error);
    CHECK(fmi2GetFMUstate(c, &state) == fmi2OK && state != NULL);
    CHECK(fmi2SerializedFMUstateSize(c, state, &size) == fmi2OK && size > 0);
    CHECK(fmi2SetFMUstate(c, state) == fmi2OK);
    CHECK(fmi2FreeFMUstate(c, &state) == fmi2OK && state == NULL);
    CHECK(fmi2GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, NULL) == fmi2Error);
    CHECK(fmi2Terminate(c) == fmi2OK);
    CHECK(fmi2Reset(c) == fmi2OK);
    CHECK(fmi2GetReal(c, &vr_t1, 1, &x) == fmi2OK && x == 300.0); /* start value again */
    fmi2FreeInstance(c);
    fmi2FreeInstance(NULL);

done:
    printf("C harness: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
