/* pamsim's FMI 2.0 logger callback.
 *
 * fmi2CallbackLogger is variadic, which stable Rust cannot define. This shim formats the message with
 * vsnprintf (growing the buffer when needed) and hands the finished text to the Rust function
 * `pamsim_log_message`, together with the componentEnvironment pointer that pamsim passed to
 * fmi2Instantiate, so the message is routed with the instance name and category. The Rust side never
 * unwinds across this boundary (it catches panics), whatever the status (fmi2Pending included). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include "fmi2_abi.h"

extern void pamsim_log_message(fmi2ComponentEnvironment environment, fmi2String instance_name,
                               fmi2Status status, fmi2String category, const char *message);

void pamsim_logger(fmi2ComponentEnvironment environment, fmi2String instance_name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char stack_buffer[1024];
    va_list args;
    int needed;

    if (message == NULL) {
        pamsim_log_message(environment, instance_name, status, category, "");
        return;
    }
    va_start(args, message);
    needed = vsnprintf(stack_buffer, sizeof stack_buffer, message, args);
    va_end(args);
    if (needed < 0) {
        pamsim_log_message(environment, instance_name, status, category, message);
        return;
    }
    if ((size_t)needed < sizeof stack_buffer) {
        pamsim_log_message(environment, instance_name, status, category, stack_buffer);
        return;
    }
    {
        char *heap_buffer = malloc((size_t)needed + 1);
        if (heap_buffer == NULL) {
            pamsim_log_message(environment, instance_name, status, category, stack_buffer);
            return;
        }
        va_start(args, message);
        vsnprintf(heap_buffer, (size_t)needed + 1, message, args);
        va_end(args);
        pamsim_log_message(environment, instance_name, status, category, heap_buffer);
        free(heap_buffer);
    }
}

void *pamsim_allocate_memory(size_t count, size_t size) { return calloc(count, size); }
void pamsim_free_memory(void *pointer) { free(pointer); }
