<?xml version="1.0"?>
<package format="3">
  <name>rugbot_common</name>
  <version>0.1.0</version>
  <description>What every Rugbot nodelet shares: the guard that logs a callback's exception
    instead of letting it end the nodelet manager.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rosconsole</depend>
  <test_depend>roscpp</test_depend>
</package>
