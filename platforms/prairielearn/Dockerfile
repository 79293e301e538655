# The grading image for PrairieLearn questions graded by shadecheck. PrairieLearn runs any image
# public on Docker Hub ("External Grading"), so this one is Debian 12, the system the project's
# .deb is built on: apt installs it with its Depends, Mesa's OSMesa (libosmesa6) among them, on the
# Mesa 22.3 llvmpipe the tolerance bands were derived on. Build in this folder, the .deb beside:
#   cp BUILD/shadecheck_*.deb . && docker build -t COURSE/shadecheck-grader . && docker push COURSE/shadecheck-grader
FROM debian:12
COPY shadecheck_*.deb /tmp/
# jq: grade.sh checks that the results are whole JSON and trims them to PrairieLearn's 1 MB.
RUN apt-get update && \
    apt-get install -y --no-install-recommends /tmp/shadecheck_*.deb jq && \
    rm -rf /var/lib/apt/lists/* /tmp/shadecheck_*.deb
COPY grade.sh /usr/local/bin/shadecheck-prairielearn
# Fails the build, not a student's submission, when the image cannot render: the lecture's own
# directional shader, graded.
RUN cd /tmp && shadecheck grade /usr/share/shadecheck/shaders --filter 'directional/*' \
      --report-dir /tmp/check > /tmp/check.log 2>&1 || { tail -n 30 /tmp/check.log; exit 1; }; \
    rm -rf /tmp/check /tmp/check.log
ENTRYPOINT ["/usr/local/bin/shadecheck-prairielearn"]
