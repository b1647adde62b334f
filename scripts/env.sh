# Sourced by the project's scripts: one place for the environment every build and run uses.
# Debian's ROS lives under /usr; the pyenv python3 shim that may come first on PATH has no ROS
# modules, so /usr/bin goes first.
RUGBOT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export RUGBOT_ROOT
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
unset PYTHONPATH PYENV_VERSION
export ROS_HOME="${ROS_HOME:-$RUGBOT_ROOT/build/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
export CCACHE_DIR="${CCACHE_DIR:-$RUGBOT_ROOT/build/ccache}"
# The devel space, once built, puts our packages on ROS_PACKAGE_PATH and our libraries on the
# linker path.
rugbot_source_devel() {
  if [ -f "$RUGBOT_ROOT/devel/setup.bash" ]; then
    # setup.bash reads unset variables.
    set +u
    # shellcheck disable=SC1091
    source "$RUGBOT_ROOT/devel/setup.bash"
    set -u
  fi
}
