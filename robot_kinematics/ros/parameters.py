# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Declaring, validating and applying a node's parameters.

A node describes its parameters as ``{name: (default, description)}`` and
gives a ``build(values)`` function that turns a full set of values into what
the node runs on, raising ``ValueError`` with the reason when they do not fit
together (any other exception rejects the change too). A change is validated by building from the
current values overlaid with the change (ros2/demos ``set_parameters_callback``):
a failure rejects it with that reason, a success is applied after the set.
"""

from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult


def declare(node, specs: dict) -> dict:
    """Declare every parameter of ``specs``; return their current values by name."""
    for name, (default, description) in specs.items():
        node.declare_parameter(name, default, ParameterDescriptor(description=description))
    return {name: node.get_parameter(name).value for name in specs}


def guard(node, specs: dict, build, apply) -> None:
    """Validate changes to ``specs`` with ``build`` and hand what it built to ``apply``."""
    pending = []

    def validate(parameters):
        values = {name: node.get_parameter(name).value for name in specs}
        values.update({p.name: p.value for p in parameters if p.name in specs})
        try:
            built = build(values)
        except Exception as error:  # any failure to build rejects the change; the node lives on
            node.get_logger().warning(f'rejected parameters: {error}')
            return SetParametersResult(successful=False, reason=str(error))
        pending.append(built)
        return SetParametersResult(successful=True)

    def apply_pending(_parameters):
        while pending:
            apply(pending.pop(0))

    node.add_on_set_parameters_callback(validate)
    node.add_post_set_parameters_callback(apply_pending)


def floats(values, name: str, count: int) -> tuple[float, ...]:
    """``values`` as ``count`` floats; ValueError naming ``name`` otherwise."""
    values = tuple(float(v) for v in values)
    if len(values) != count:
        raise ValueError(f'{name} must hold {count} numbers, got {len(values)}')
    return values
