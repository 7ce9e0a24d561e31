/* A minimal third-party controller for the cargo-airship SSP system, written in plain C from
 * the published interface alone (docs/controller-interface.md) and the FMI 2.0 standard; it
 * shares no code with the project's export layer. tests/test_system.py compiles it with
 *   gcc -std=c99 -O2 -ffp-contract=off -shared -fPIC
 * and zips it with modelDescription.xml into an FMU.
 *
 * The law (one evaluation per fmi2DoStep, on the inputs held at the step's start; the outputs
 * stay until the next step, so with the system's 0.02 s controller step it is a 50 Hz law):
 *   target climb rate   v_d   = clip(0.1 1/s (3 m - baro_altitude), -0.7, +0.7) m/s
 *   climb-rate excess   e     = gnss_climb_rate - v_d   (> 0: too light, take water in)
 *   pump_speed_cmd            = N_R clip(5 s/m e, 0, 1), N_R = 1450 rpm
 *   valve_middle_cmd          = clip(-2 s/m e, 0, 1)
 *   valve_front_cmd = valve_rear_cmd = 0, fill_split = 0.5
 *   cargo_release             latched once abs(baro_altitude - 3 m) <= 0.5 m and abs(gnss_climb_rate) <= 0.05 m/s
 *   mission_phase             1 until the release, then 2; phase_time = time since that change
 * The allocation diagnostics are 0 / false (no allocation), the estimates 0 (no estimation), the
 * ballast plan not made (status 0, water 0). A step whose inputs are not all
 * finite outputs the safe command (pump stopped, valves shut, split 0.5), sets input_fault and
 * keeps the phase. Before the first step the outputs are the at-rest command (their start
 * values in modelDescription.xml).
 *
 * The FMI 2.0 types and function signatures below mirror the standard's fmi2TypesPlatform.h
 * and fmi2FunctionTypes.h (the headers are not installed on this machine). */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- fmi2TypesPlatform.h ---------------------------------------------------------------- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
#define fmi2True 1
#define fmi2False 0

/* --- fmi2FunctionTypes.h ---------------------------------------------------------------- */
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))

/* --- the model -------------------------------------------------------------------------- */
#define GUID "{8c4a7e1d-52b3-4f09-9a6e-3d1b7c2e5f80}"

/* Value references, in modelDescription.xml order. */
enum {
    /* Real inputs */
    VR_BARO_ALTITUDE, VR_GNSS_ALTITUDE, VR_GNSS_CLIMB_RATE, VR_GNSS_VELOCITY_FORWARD,
    VR_GNSS_VELOCITY_RIGHT, VR_AHRS_ROLL, VR_AHRS_PITCH,
    VR_GYRO_P, VR_GYRO_Q, VR_GYRO_R, VR_TANK_LEVEL_FRONT, VR_TANK_LEVEL_MIDDLE, VR_TANK_LEVEL_REAR,
    VR_LOAD_CELL_FORCE, VR_PUMP_SPEED_MEASURED, VR_VALVE_FRONT_POSITION, VR_VALVE_MIDDLE_POSITION,
    VR_VALVE_REAR_POSITION, VR_STATIC_PRESSURE, VR_OUTSIDE_AIR_TEMPERATURE,
    VR_LIFTING_GAS_TEMPERATURE, VR_INTAKE_FLOW, VR_VERTICAL_ACCELERATION,
    N_INPUTS,
    /* Real outputs */
    VR_PUMP_SPEED_CMD = N_INPUTS, VR_VALVE_FRONT_CMD, VR_VALVE_MIDDLE_CMD, VR_VALVE_REAR_CMD,
    VR_FILL_SPLIT, VR_PHASE_TIME, VR_BALLAST_FLOW_REQUEST, VR_PITCH_MOMENT_REQUEST,
    VR_DRAIN_FRONT_REQUEST, VR_DRAIN_REAR_REQUEST, VR_ACHIEVED_DRAIN_FLOW,
    VR_ACHIEVED_PITCH_MOMENT, VR_ALLOCATION_RESIDUAL,
    /* the estimates of the interface: this controller estimates nothing, they stay 0 */
    VR_ALTITUDE_ESTIMATE, VR_CLIMB_RATE_ESTIMATE, VR_PITCH_RATE_ESTIMATE, VR_HEAVINESS_ESTIMATE, VR_MASS_ESTIMATE, VR_CG_X_ESTIMATE,
    VR_CG_Z_ESTIMATE, VR_INERTIA_YY_ESTIMATE, VR_INERTIA_YY_RATE_ESTIMATE, VR_PITCH_MOMENT_ESTIMATE,
    N_REALS,
    /* Integer output */
    VR_MISSION_PHASE = N_REALS,
    /* Boolean outputs */
    VR_CARGO_RELEASE, VR_ALLOCATION_SATURATED, VR_VALVE_CAPACITY_SATURATED, VR_INPUT_FAULT,
    N_VARIABLES
};
/* The ballast plan of the interface: this controller makes none; its status stays 0 (not
 * made yet) and the planned water 0. */
enum { VR_BALLAST_PLAN_STATUS = N_VARIABLES, VR_PLANNED_HOVER_WATER, VR_PLANNED_END_WATER };
#define FIRST_BOOLEAN VR_CARGO_RELEASE
#define N_BOOLEANS (N_VARIABLES - FIRST_BOOLEAN)

static const double INPUT_START[N_INPUTS] = {
    50.0, 50.0, 0.0, 0.0,
    0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    9773.12106365, 0.0, 0.0, 0.0,
    0.0, 100725.77656192872, 287.825,
    287.825, 0.0, 0.0,
};

static const double RATED_SPEED_RAD_S = 151.84364492350667; /* 1450 rpm */
static const double HOVER_ALTITUDE_M = 3.0;

typedef enum { STATE_INSTANTIATED, STATE_INITIALIZATION, STATE_STEPPING, STATE_TERMINATED } State;

typedef struct {
    fmi2CallbackFunctions callbacks;
    char *name;
    int logging;
    State state;
    double time;
    double phase_start;
    double real[N_REALS];
    int phase;
    int boolean[N_BOOLEANS];
} Instance;

static void log_message(const Instance *c, fmi2Status status, const char *category, const char *format, ...) {
    char text[512];
    va_list args;
    if (c->callbacks.logger == NULL || (status == fmi2OK && !c->logging)) return;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    for (char *s = text; *s; ++s) {
        if (*s == '%') *s = ' '; /* the logger treats the message as a printf format */
    }
    c->callbacks.logger(c->callbacks.componentEnvironment, c->name, status, category, text);
}

static fmi2Status fail(const Instance *c, const char *function, const char *why) {
    log_message(c, fmi2Error, "logStatusError", "%s: %s", function, why);
    return fmi2Error;
}

static void at_rest(Instance *c) {
    for (int i = 0; i < N_INPUTS; ++i) c->real[i] = INPUT_START[i];
    for (int i = N_INPUTS; i < N_REALS; ++i) c->real[i] = 0.0;
    c->real[VR_FILL_SPLIT] = 0.5;
    c->phase = 1;
    for (int i = 0; i < N_BOOLEANS; ++i) c->boolean[i] = fmi2False;
    c->time = 0.0;
    c->phase_start = 0.0;
}

static double clip(double x, double low, double high) {
    return x < low ? low : (x > high ? high : x);
}

/* The law of the header comment on the inputs held at the step's start. */
static void control(Instance *c, double step_end) {
    double *x = c->real;
    int finite = 1;
    for (int i = 0; i < N_INPUTS; ++i) finite = finite && isfinite(x[i]);
    c->boolean[VR_INPUT_FAULT - FIRST_BOOLEAN] = !finite;
    x[VR_VALVE_FRONT_CMD] = 0.0;
    x[VR_VALVE_REAR_CMD] = 0.0;
    x[VR_FILL_SPLIT] = 0.5;
    if (!finite) {
        x[VR_PUMP_SPEED_CMD] = 0.0;
        x[VR_VALVE_MIDDLE_CMD] = 0.0;
    } else {
        double target = clip(0.1 * (HOVER_ALTITUDE_M - x[VR_BARO_ALTITUDE]), -0.7, 0.7);
        double excess = x[VR_GNSS_CLIMB_RATE] - target;
        x[VR_PUMP_SPEED_CMD] = RATED_SPEED_RAD_S * clip(5.0 * excess, 0.0, 1.0);
        x[VR_VALVE_MIDDLE_CMD] = clip(-2.0 * excess, 0.0, 1.0);
        if (c->phase == 1 && fabs(x[VR_BARO_ALTITUDE] - HOVER_ALTITUDE_M) <= 0.5 && fabs(x[VR_GNSS_CLIMB_RATE]) <= 0.05) {
            c->phase = 2;
            c->phase_start = c->time;
            c->boolean[VR_CARGO_RELEASE - FIRST_BOOLEAN] = fmi2True;
        }
    }
    x[VR_PHASE_TIME] = step_end - c->phase_start;
}

/* --- FMI 2.0 common functions ----------------------------------------------------------- */
EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[]) {
    (void)nCategories;
    (void)categories;
    ((Instance *)c)->logging = loggingOn;
    return fmi2OK;
}

EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                     fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                     fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL) return NULL;
    Instance probe = {.callbacks = *functions, .name = (char *)(instanceName ? instanceName : "?")};
    if (fmuType != fmi2CoSimulation) {
        fail(&probe, "fmi2Instantiate", "this FMU supports Co-Simulation only");
        return NULL;
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, GUID) != 0) {
        fail(&probe, "fmi2Instantiate", "GUID does not match modelDescription.xml");
        return NULL;
    }
    Instance *c = calloc(1, sizeof *c);
    if (c == NULL) return NULL;
    memcpy(&c->callbacks, functions, sizeof c->callbacks);
    c->name = malloc(strlen(probe.name) + 1);
    if (c->name == NULL) {
        free(c);
        return NULL;
    }
    strcpy(c->name, probe.name);
    c->logging = loggingOn;
    c->state = STATE_INSTANTIATED;
    at_rest(c);
    return c;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
    Instance *instance = c;
    if (instance == NULL) return;
    free(instance->name);
    free(instance);
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                      fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    Instance *instance = c;
    if (instance->state != STATE_INSTANTIATED) return fail(instance, "fmi2SetupExperiment", "only allowed after fmi2Instantiate");
    instance->time = startTime;
    instance->phase_start = startTime;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *instance = c;
    if (instance->state != STATE_INSTANTIATED) return fail(instance, "fmi2EnterInitializationMode", "wrong state");
    instance->state = STATE_INITIALIZATION;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *instance = c;
    if (instance->state != STATE_INITIALIZATION) return fail(instance, "fmi2ExitInitializationMode", "wrong state");
    instance->state = STATE_STEPPING;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    ((Instance *)c)->state = STATE_TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance *instance = c;
    instance->state = STATE_INSTANTIATED;
    at_rest(instance);
    return fmi2OK;
}

static int bad_reference(const Instance *c, const char *function, fmi2ValueReference vr, int first, int end) {
    if ((int)vr >= first && (int)vr < end) return 0;
    log_message(c, fmi2Error, "logStatusError", "%s: no variable of this type has value reference %u", function, vr);
    return 1;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < nvr; ++i) {
        if (vr[i] == VR_PLANNED_HOVER_WATER || vr[i] == VR_PLANNED_END_WATER) {
            value[i] = 0.0;
            continue;
        }
        if (bad_reference(instance, "fmi2GetReal", vr[i], 0, N_REALS)) return fmi2Error;
        value[i] = instance->real[vr[i]];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < nvr; ++i) {
        if (vr[i] == VR_BALLAST_PLAN_STATUS) {
            value[i] = 0;
            continue;
        }
        if (bad_reference(instance, "fmi2GetInteger", vr[i], VR_MISSION_PHASE, VR_MISSION_PHASE + 1)) return fmi2Error;
        value[i] = instance->phase;
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < nvr; ++i) {
        if (bad_reference(instance, "fmi2GetBoolean", vr[i], FIRST_BOOLEAN, N_VARIABLES)) return fmi2Error;
        value[i] = instance->boolean[vr[i] - FIRST_BOOLEAN];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : fail(c, "fmi2GetString", "this FMU has no String variables");
}

/* Only the inputs can be set (the FMU has no parameters). */
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < nvr; ++i) {
        if (bad_reference(instance, "fmi2SetReal", vr[i], 0, N_INPUTS)) return fmi2Error;
        instance->real[vr[i]] = value[i];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : fail(c, "fmi2SetInteger", "this FMU has no Integer inputs");
}

EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : fail(c, "fmi2SetBoolean", "this FMU has no Boolean inputs");
}

EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : fail(c, "fmi2SetString", "this FMU has no String variables");
}

/* canGetAndSetFMUstate, canSerializeFMUstate and providesDirectionalDerivative are false. */
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) {
    (void)state;
    return fail(c, "fmi2GetFMUstate", "not supported");
}

EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    (void)state;
    return fail(c, "fmi2SetFMUstate", "not supported");
}

EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) {
    (void)state;
    return fail(c, "fmi2FreeFMUstate", "not supported");
}

EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size) {
    (void)state;
    (void)size;
    return fail(c, "fmi2SerializedFMUstateSize", "not supported");
}

EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
    (void)state;
    (void)bytes;
    (void)size;
    return fail(c, "fmi2SerializeFMUstate", "not supported");
}

EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state) {
    (void)bytes;
    (void)size;
    (void)state;
    return fail(c, "fmi2DeSerializeFMUstate", "not supported");
}

EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[], size_t nUnknown,
                                               const fmi2ValueReference known[], size_t nKnown,
                                               const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    (void)unknown;
    (void)nUnknown;
    (void)known;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return fail(c, "fmi2GetDirectionalDerivative", "not supported");
}

/* --- FMI 2.0 Co-Simulation functions ---------------------------------------------------- */
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                              const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return fail(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}

EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                               const fmi2Integer order[], fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return fail(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                             fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    (void)noSetFMUStatePriorToCurrentPoint;
    Instance *instance = c;
    if (instance->state != STATE_STEPPING) return fail(instance, "fmi2DoStep", "only allowed after fmi2ExitInitializationMode");
    if (!(communicationStepSize > 0.0)) return fail(instance, "fmi2DoStep", "the communication step must be > 0");
    instance->time = currentCommunicationPoint;
    control(instance, currentCommunicationPoint + communicationStepSize);
    instance->time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
    return fail(c, "fmi2CancelStep", "steps are synchronous (canRunAsynchronuously is false)");
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)c;
    (void)s;
    (void)value;
    return fmi2Discard;
}

EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = ((Instance *)c)->time;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)c;
    (void)s;
    (void)value;
    return fmi2Discard;
}

EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    if (s != fmi2Terminated) return fmi2Discard;
    *value = ((Instance *)c)->state == STATE_TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)c;
    (void)s;
    (void)value;
    return fmi2Discard;
}
