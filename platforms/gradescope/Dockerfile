# Gradescope's "Manual Docker Configuration" (its manual_docker page): the image must inherit
# from gradescope/autograder-base (Ubuntu, Fedora, CentOS, Rocky: its docs list no Debian), so the
# Debian 12 runtime is made in a debian:12 stage and installed by setup.sh as for a zip upload.
# Build in this folder, the .deb copied into it:
#   cp BUILD/shadecheck_*.deb . && docker build -t COURSE/shadecheck-grader .
FROM debian:12 AS runtime
COPY shadecheck_*.deb make-runtime.sh /tmp/build/
RUN bash /tmp/build/make-runtime.sh /tmp/build/shadecheck_*.deb /tmp/build

ARG BASE_TAG=latest
FROM gradescope/autograder-base:${BASE_TAG}
COPY --from=runtime /tmp/build/shadecheck-runtime-*.tar.gz /autograder/source/
COPY setup.sh run_autograder /autograder/source/
RUN cp /autograder/source/run_autograder /autograder/run_autograder && \
    chmod +x /autograder/run_autograder && bash /autograder/source/setup.sh
# The base image's CMD and ENTRYPOINT start Gradescope's harness: not redefined.
