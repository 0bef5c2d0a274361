/*
 * The FMI 2.0 logger callback (fmi2CallbackLogger), written in C because it is variadic.
 *
 * It formats the FMU's printf-style message with vsnprintf and hands the finished string to a
 * plain (non-variadic) Rust function whose address travels in the componentEnvironment, so the
 * Rust side needs no exported symbol and no variadic ABI.
 */
#include <stdarg.h>
#include <stdio.h>

/* Must match `LogSink` in ffi/callbacks.rs (#[repr(C)]). */
typedef struct {
    void (*sink)(void *context, const char *instance, int status, const char *category,
                 const char *message);
    void *context;
} cosim_log_sink;

void cosim_fmi2_logger(void *env, const char *instance, int status, const char *category,
                              const char *message, ...) {
    cosim_log_sink *target = (cosim_log_sink *)env;
    char text[2048];
    va_list args;
    if (target == NULL || target->sink == NULL) {
        return;
    }
    if (message == NULL) {
        text[0] = '\0';
    } else {
        va_start(args, message);
        vsnprintf(text, sizeof text, message, args);
        va_end(args);
    }
    target->sink(target->context, instance, status, category, text);
}
