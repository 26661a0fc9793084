# SPDX-License-Identifier: BSD-3-Clause
"""The pvpython tests' tally: each check counted, each failure one line,
and the closing line 'N passed, N failed' that scripts/paraview.sh reads."""


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def expect(self, condition, what):
        if condition:
            self.passed += 1
        else:
            self.failed += 1
            print("FAIL: " + what)

    def report(self):
        """Prints the closing line; 1 on any failure, else 0 (the exit status)."""
        print("%d passed, %d failed" % (self.passed, self.failed))
        return 1 if self.failed else 0
