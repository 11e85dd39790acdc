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
    _guard(node, specs, build, apply, values)
    return built


def current_values(node, specs: dict) -> dict:
    """Read the node's values of ``specs``, arrays as tuples so that values compare equal."""
    return {name: _plain(node.get_parameter(name).value) for name in specs}


def _plain(value):
    return tuple(value) if isinstance(value, (list, tuple, array)) else value


def _guard(node, specs: dict, build, apply, built_from: dict) -> None:
    """
    Validate changes to ``specs`` with ``build`` and hand what it built to ``apply``.

    ``built_from`` holds the values the node's current state was built from.
    """
    state = {'applied': dict(built_from), 'candidate': None, 'pending': None}

    def validate(parameters):
        values = current_values(node, specs)
        values.update({p.name: _plain(p.value) for p in parameters if p.name in specs})
        try:
            built = build(values)
        except Exception as error:  # any failure to build rejects the change; the node lives on
            reason = shorten(str(error), 300)
            node.get_logger().warning(f'rejected parameters: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        state['candidate'] = (values, built)
        return SetParametersResult(successful=True)

    def schedule(_parameters):
        state['pending'] = state['candidate']
        flush_timer.reset()

    def flush():
        flush_timer.cancel()
        pending, state['pending'] = state['pending'], None
        if pending is not None and pending[0] != state['applied']:
            state['applied'] = pending[0]
            apply(pending[1])

    # A steady clock, so that the flush also runs while a simulated /clock stands still.
    flush_timer = node.create_timer(0.0, flush, clock=Clock(clock_type=ClockType.STEADY_TIME))
    flush_timer.cancel()
    _SETTLE[node] = flush
    node.add_on_set_parameters_callback(validate)
    node.add_post_set_parameters_callback(schedule)


_SETTLE = weakref.WeakKeyDictionary()
"""Each managed node's flush of accepted changes not yet applied."""


def settle(node) -> None:
    """
    Apply an accepted parameter change now if its rebuild is still waiting for the timer.

    A change is applied from a timer, so that the parameters of one ``ros2 param set``
    call (validated one by one) rebuild once; a request that arrives before that timer
    runs (on a busy executor) must still see the change its caller has been told took.
    """
    flush = _SETTLE.get(node)
    if flush is not None:
        flush()


def floats(values, name: str, count: int) -> tuple[float, ...]:
    """``values`` as ``count`` floats; ValueError naming ``name`` otherwise."""
    if len(values) != count:
        raise ValueError(f'{name} must hold {count} numbers, got {len(values)}')
    return tuple(float(v) for v in values)


def names(values, name: str, count: int, max_length: int) -> tuple[str, ...]:
    """``values`` as ``count`` distinct non-empty names of at most ``max_length`` characters."""
    values = tuple(values)
    if (len(values) != count or len(set(values)) != count
            or not all(0 < len(v) <= max_length for v in values)):
        raise ValueError(f'{name} must hold {count} distinct names of 1 to {max_length} '
                         f'characters, got {preview(list(values))}')
    return values


def frame(value: str, name: str, max_length: int) -> str:
    """``value`` as a frame id: non-empty, at most ``max_length`` characters."""
    if not 0 < len(value) <= max_length:
        raise ValueError(f'{name} must be a frame id of 1 to {max_length} characters, '
                         f'got {preview(value)}')
    return value
