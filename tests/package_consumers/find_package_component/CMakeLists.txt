# Configures only: find_package(capillary REQUIRED COMPONENTS ${WANT}); the test checks the
# failure message names the component.
cmake_minimum_required(VERSION 3.21)
project(capillary_consumer_component LANGUAGES CXX)
find_package(capillary 0.1 CONFIG REQUIRED COMPONENTS ${WANT})
