"""The errors and warnings VTK reports through vtkOutputWindow, for the bad-input tests of the
Python package (TestBadInput.py here) and of the ParaView plugin (Testing/ParaView/TestBadInput.py).
"""
import re

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkOutputWindow

FILTER = "vtkGlobalCubeRadiosity"
# The notice VTK's executive adds after every failed RequestData.
EXECUTIVE_NOTICE = "returned failure for request"
# vtkErrorMacro and vtkWarningMacro: "ERROR: In FILE, line L\nCLASS (ADDRESS): MESSAGE\n...".
REPORT = re.compile(r"(?:ERROR|Warning): In [^\n]*, line \d+\n(\S+) \([^)]*\): ([^\n]*)")


class Reports:
    """Collects the reports of vtkOutputWindow's ErrorEvent and WarningEvent as (class, first line
    of the message). Text that is not a VTK report is left out: pvpython sends Python's stderr to
    the output window as errors too."""

    def __init__(self):
        self.errors = []
        self.warnings = []
        window = vtkOutputWindow.GetInstance()
        window.AddObserver(vtkCommand.ErrorEvent, self._on_error)
        window.AddObserver(vtkCommand.WarningEvent, self._on_warning)

    @calldata_type(VTK_STRING)
    def _on_error(self, caller, event, text):
        self.errors += REPORT.findall(text)

    @calldata_type(VTK_STRING)
    def _on_warning(self, caller, event, text):
        self.warnings += REPORT.findall(text)

    def take(self):
        """The reports since the last call: (the filter's error messages, the other errors,
        the warnings)."""
        own = [message for reporter, message in self.errors if reporter == FILTER]
        others = [f"{reporter}: {m}" for reporter, m in self.errors if reporter != FILTER]
        warnings = [f"{reporter}: {m}" for reporter, m in self.warnings]
        self.errors, self.warnings = [], []
        return own, others, warnings

    def check_one_clear_error(self, expected):
        """The failures (strings) of a bad run: exactly one error from the filter, containing each
        text of `expected`; no other error than the executive's notice; no warning."""
        own, others, warnings = self.take()
        failures = []
        if len(own) != 1:
            failures.append(f"{len(own)} errors from the filter instead of one: {own}")
        elif not all(text in own[0] for text in expected):
            failures.append(f"the error '{own[0]}' does not contain {expected}")
        unexpected = [m for m in others if EXECUTIVE_NOTICE not in m] + warnings
        if unexpected:
            failures.append(f"further reports: {unexpected}")
        return failures

    def check_quiet(self):
        """The failures of a run that must report nothing."""
        own, others, warnings = self.take()
        return [f"reports {own + others + warnings}"] if own or others or warnings else []
