"""What the Python tests check in the FMUs' log messages. The recorder
itself is the project's (``common.LogRecorder``, a plain ctypes logger
callback that keeps each message as the FMU formatted it).

`fmpy.logging.addLoggerProxy` is not used: its C proxy calls ONE
process-wide Python target, so a test-local proxy target outlives its
callback and crashes every later instance that uses fmpy's default
callbacks."""

from common import FMI2_ERROR, LogRecorder, _unescape as unescape  # noqa: F401 (re-exported)

# The end of every message of a call that returns fmi2Error.
ERROR_STATE_NEXT = (
    "the instance is now in the error state; go on with fmi2SetFMUstate "
    "(a state saved earlier), fmi2Reset, or fmi2FreeInstance"
)
