# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""The ament linters as tests, as in ros2/examples, on this repository's Python and XML."""

import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
PYTHON_SOURCES = ('robot_kinematics', 'test', 'bench', 'scripts', 'launch', 'setup.py')
PYTHON_PATHS = [str(ROOT / name) for name in PYTHON_SOURCES]
PACKAGE_XMLS = [ROOT / 'package.xml', ROOT / 'robot_kinematics_msgs' / 'package.xml']


@pytest.mark.flake8
@pytest.mark.linter
def test_flake8():
    from ament_flake8.main import main_with_errors
    rc, errors = main_with_errors(argv=PYTHON_PATHS)
    assert rc == 0, f'found {len(errors)} code style errors / warnings:\n' + '\n'.join(errors)


@pytest.mark.linter
@pytest.mark.pep257
def test_pep257():
    from ament_pep257.main import main
    assert main(argv=PYTHON_PATHS) == 0, 'found docstring style errors'


@pytest.mark.copyright
@pytest.mark.linter
def test_copyright():
    sources = [path for name in PYTHON_PATHS for path in (
        pathlib.Path(name).rglob('*.py') if pathlib.Path(name).is_dir() else [pathlib.Path(name)])]
    missing = [str(path.relative_to(ROOT)) for path in sources
               if 'SPDX-License-Identifier: Apache-2.0' not in path.read_text()[:300]
               or 'Copyright' not in path.read_text()[:300]]
    assert not missing, f'no copyright and licence header in {missing}'


@pytest.mark.linter
@pytest.mark.xmllint
@pytest.mark.parametrize('path', PACKAGE_XMLS, ids=lambda p: str(p.relative_to(ROOT)))
def test_package_xml(path):
    """Each package.xml parses as REP 149 (format 3), as rosdep and colcon read it."""
    from catkin_pkg.package import parse_package
    package = parse_package(str(path))
    package.validate()
    assert package.package_format == 3
    assert package.version == parse_package(str(ROOT / 'package.xml')).version
