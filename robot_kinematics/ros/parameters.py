# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Declaring, validating and applying a node's parameters.

A node describes its parameters as ``{name: Spec(...)}`` and gives a
``build(values)`` function that turns a full set of values into what the node
runs on, raising ``ValueError`` with the reason when they do not fit together
(any other exception rejects the change too). A change is validated by
building from the current values overlaid with the change (ros2/demos
``set_parameters_callback``): a failure rejects it with that reason. What a
success built is applied once, after the service request that carried the
change has been answered, so that the several parameters of one request (a
``ros2 param load``, a non-atomic ``set_parameters``) give one rebuild; a
change that leaves every value as it was applies nothing.
"""

from array import array
from dataclasses import dataclass
import weakref

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)
from rclpy.clock import Clock, ClockType
from rclpy.exceptions import InvalidParameterValueException, ParameterException
from robot_kinematics.core.validation import preview, shorten


@dataclass(frozen=True)
class Spec:
    """
    One parameter: its default, description (with the unit) and range.

    ``ros2 param describe`` shows them; values outside the range are refused
    by rclpy before ``build`` sees them.
    """

    default: object
    description: str
    low: float | int | None = None
    high: float | int | None = None
    read_only: bool = False

    def descriptor(self) -> ParameterDescriptor:
        """Build the ``ParameterDescriptor`` of this spec."""
        descriptor = ParameterDescriptor(description=self.description, read_only=self.read_only)
        if self.low is not None and isinstance(self.default, int):
            descriptor.integer_range = [IntegerRange(from_value=self.low, to_value=self.high,
                                                     step=0)]
        elif self.low is not None:
            descriptor.floating_point_range = [FloatingPointRange(
                from_value=float(self.low), to_value=float(self.high), step=0.0)]
        return descriptor


MAX_NAME_LENGTH = 4096
"""Largest ``max_name_length`` a node accepts, characters: it bounds every kept name."""

NAME_LENGTH = Spec(256, 'longest accepted frame id or joint name, characters', 1,
                   MAX_NAME_LENGTH)
"""The ``max_name_length`` parameter every node declares."""


def manage(node, specs: dict, build, apply):
    """
    Declare ``specs``, build from their values and keep later changes going through ``build``.

    Returns what the start-up values built (raising what ``build`` raises on
    them); each accepted change hands what it built to ``apply``.
    """
    for name, spec in specs.items():
        try:
            node.declare_parameter(name, spec.default, spec.descriptor())
        except InvalidParameterValueException:  # the only check at declaration: the range
            raise ValueError(f'{name} must be from {spec.low:g} to {spec.high:g} '
                             f'({spec.description})') from None
        except ParameterException as error:  # rclpy appends the name it already gave
            raise ValueError(str(error).removesuffix(f': {name}')) from None
    values = current_values(node, specs)
    built = build(values)
    _GUARDS[node] = _Guard(node, specs, build, apply, values)
    return built


def current_values(node, specs: dict) -> dict:
    """Read the node's values of ``specs``, arrays as tuples so that values compare equal."""
    return {name: _plain(node.get_parameter(name).value) for name in specs}


def _plain(value):
    return tuple(value) if isinstance(value, (list, tuple, array)) else value


class _Guard:
    """
    Validate changes to ``specs`` with ``build`` and hand what it built to ``apply``.

    ``applied`` holds the values the node's current state was built from,
    ``candidate`` what the last accepted change built (with its values), and
    ``pending`` that candidate once the change is set, until the flush applies it.
    """

    def __init__(self, node, specs: dict, build, apply, built_from: dict):
        self._node, self._specs, self._build, self._apply = node, specs, build, apply
        self.applied, self.candidate, self.pending = dict(built_from), None, None
        # A steady clock, so that the flush also runs while a simulated /clock stands still.
        self._timer = node.create_timer(0.0, self.flush,
                                        clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._timer.cancel()
        node.add_on_set_parameters_callback(self._validate)
        node.add_post_set_parameters_callback(self._schedule)

    def _validate(self, changed) -> SetParametersResult:
        values = current_values(self._node, self._specs)
        values.update({p.name: _plain(p.value) for p in changed if p.name in self._specs})
        try:
            built = self._build(values)
        except Exception as error:  # any failure to build rejects the change; the node lives on
            reason = shorten(str(error), 300)
            self._node.get_logger().warning(f'rejected parameters: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        self.candidate = (values, built)
        return SetParametersResult(successful=True)

    def _schedule(self, _changed) -> None:
        self.pending = self.candidate
        self._timer.reset()

    def flush(self) -> None:
        """Apply the pending change, if any and if it differs from what is applied."""
        self._timer.cancel()
        pending, self.pending = self.pending, None
        if pending is not None and pending[0] != self.applied:
            self.applied = pending[0]
            self._apply(pending[1])


_GUARDS = weakref.WeakKeyDictionary()
"""Each managed node's guard of its parameters."""


def settle(node) -> None:
    """
    Apply an accepted parameter change now if its rebuild is still waiting for the timer.

    A change is applied from a timer, so that the parameters of one ``ros2 param set``
    call (validated one by one) rebuild once; a request that arrives before that timer
    runs (on a busy executor) must still see the change its caller has been told took.
    """
    guard = _GUARDS.get(node)
    if guard is not None:
        guard.flush()


def floats(values, name: str, count: int) -> tuple[float, ...]:
    """``values`` as ``count`` floats; ValueError naming ``name`` otherwise."""
    if len(values) != count:
        raise ValueError(f'{name} must hold {count} numbers, got {len(values)}')
    return tuple(float(v) for v in values)


def frame(value: str, name: str, max_length: int) -> str:
    """``value`` as a frame id: non-empty, at most ``max_length`` characters."""
    if not 0 < len(value) <= max_length:
        raise ValueError(f'{name} must be a frame id of 1 to {max_length} characters, '
                         f'got {preview(value)}')
    return value
