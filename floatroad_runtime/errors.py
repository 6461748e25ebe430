"""The one exception type for bad user input; the CLI turns it into a one-line message, exit 2."""

from __future__ import annotations


class InputError(ValueError):
    """Invalid user input: names the field, the offending value and what is allowed."""

    def __init__(self, field: str, value: object, allowed: str) -> None:
        self.field = field
        self.value = value
        self.allowed = allowed
        super().__init__(f"{field} = {value!r} is not allowed: {allowed}")
