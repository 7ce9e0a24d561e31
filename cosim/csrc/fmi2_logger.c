/* The importer's fmi2CallbackLogger (FMI 2.0, fmi2FunctionTypes.h).
 *
 * The logger is C-variadic and printf-style, which stable Rust cannot define. This function
 * formats the message with vsnprintf and forwards the result to the non-variadic Rust function
 * tools_fmi2_log_message (cosim/src/fmi/logger.rs), which files it under the instance whose
 * log sink componentEnvironment points to. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void tools_fmi2_log_message(void *env, const char *instance_name, int status,
                            const char *category, const char *message);

void tools_fmi2_logger(void *env, const char *instance_name, int status,
                       const char *category, const char *format, ...) {
    char small[1024];
    va_list args;
    int needed;

    if (format == NULL) {
        tools_fmi2_log_message(env, instance_name, status, category, "");
        return;
    }

    va_start(args, format);
    needed = vsnprintf(small, sizeof small, format, args);
    va_end(args);

    if (needed < 0) {
        /* An encoding error in the FMU's format: pass the format itself on, unformatted. */
        tools_fmi2_log_message(env, instance_name, status, category, format);
    } else if ((size_t)needed < sizeof small) {
        tools_fmi2_log_message(env, instance_name, status, category, small);
    } else {
        char *large = malloc((size_t)needed + 1);
        if (large == NULL) {
            /* Out of memory: the truncated text is better than nothing. */
            tools_fmi2_log_message(env, instance_name, status, category, small);
            return;
        }
        va_start(args, format);
        vsnprintf(large, (size_t)needed + 1, format, args);
        va_end(args);
        tools_fmi2_log_message(env, instance_name, status, category, large);
        free(large);
    }
}
