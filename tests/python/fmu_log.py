"""Capturing an FMU's log messages from Python without fmpy's logger proxy.

The FMUs pass each message already formatted as the logger's `message`
argument (`%` written `%%`, `#` written `##`, no variadic arguments), so a
plain ctypes `fmi2CallbackLoggerTYPE` receives the whole text. A
`LogRecorder` owns its callback and the `fmi2CallbackFunctions` that point
to it: keep the recorder as long as the FMU instance that was given its
`callbacks` (the object that owns the instance holds it).

`fmpy.logging.addLoggerProxy` is not used: its C proxy calls ONE
process-wide Python target, so a test-local proxy target outlives its
callback and crashes every later instance that uses fmpy's default
callbacks."""

from fmpy.fmi2 import (
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    free,
)

FMI2_ERROR = 3

# The end of every message of a call that returns fmi2Error.
ERROR_STATE_NEXT = (
    "the instance is now in the error state; go on with fmi2SetFMUstate "
    "(a state saved earlier), fmi2Reset, or fmi2FreeInstance"
)


def unescape(raw):
    """The text of a `message` argument: `%%` read as `%`, `##` as `#`."""
    return raw.replace("%%", "%").replace("##", "#")


class LogRecorder:
    """A plain logger callback that records every message.

    `messages`: (status, category, text) with the text unescaped;
    `raw`: the `message` arguments as received (bytes)."""

    def __init__(self):
        self.messages = []
        self.raw = []
        messages, raw = self.messages, self.raw  # no reference to self: no cycle

        def log(env, instance, status, category, message):
            raw.append(message)
            messages.append((status, category.decode(), unescape(message.decode())))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def errors(self):
        """Texts of the fmi2Error messages so far."""
        return [m for s, _, m in self.messages if s == FMI2_ERROR]
