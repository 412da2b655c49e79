#!/usr/bin/env bash
# test_realtime_100hz.sh split over the two test hosts (deploy/hosts/): the tracer and the
# recorder on the ground host, so every pulse crosses the veth twice.
SPLIT=1 source "$(dirname "$0")/test_realtime_100hz.sh"
