# Configures only: find_package(capillary REQUIRED COMPONENTS ${WANT}) with WANT a
# comma-separated list; the test checks that the failure message names the component.
cmake_minimum_required(VERSION 3.21)
project(capillary_consumer_component LANGUAGES CXX)
string(REPLACE "," ";" WANT "${WANT}")
find_package(capillary 0.1 CONFIG REQUIRED COMPONENTS ${WANT})
