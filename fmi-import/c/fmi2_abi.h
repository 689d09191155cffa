/* The part of the FMI 2.0 C interface that pamsim's C code needs, declared from the standard's text
 * (FMI 2.0.4, section 2.1: "Header Files and Naming of Functions", 2.1.2 "Platform Dependent
 * Definitions", 2.1.5 "Creation, Destruction and Logging of FMU Instances", 4.2.3 "Retrieving Status
 * Information from the Slave"). Used by the logger shim (logger_shim.c) and by the test FMUs
 * (../tests/c/test_fmu.c); the Rust side takes its types from the fmi-sys crate.
 *
 * Only the layout matters to the ABI: basic types, the status and type enumerations (C ints), and the
 * struct of callbacks passed to fmi2Instantiate. */
#ifndef PAMSIM_FMI2_ABI_H
#define PAMSIM_FMI2_ABI_H

#include <stddef.h>

#define fmi2TypesPlatform "default"
#define fmi2Version "2.0"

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

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;

typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;

typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    fmi2CallbackLogger logger;
    fmi2CallbackAllocateMemory allocateMemory;
    fmi2CallbackFreeMemory freeMemory;
    fmi2StepFinished stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#endif
