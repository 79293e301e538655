# GitHub Classroom autograding by shadecheck (platforms/classroom/README.md). The job runs in a
# debian:12 container, the system the project's .deb is built for, and hands its result to
# Classroom's reporter action, which posts the points for Classroom to record.
name: Autograding Tests
"on":
  - push
  - repository_dispatch
  - workflow_dispatch
permissions:
  checks: write   # the older reporter updates the job's check run; the current one needs none
  actions: read
  contents: read
jobs:
  # The job id is what the older reporter looks up its check run by: keep it.
  run-autograding-tests:
    runs-on: ubuntu-latest
    # Classroom's own commit that creates the repository is not graded.
    if: github.actor != 'github-classroom[bot]'
    container: debian:12
    timeout-minutes: 15
    steps:
      - name: Tools
        run: apt-get update -q && apt-get install -y -q --no-install-recommends ca-certificates curl jq
      - uses: actions/checkout@v4
      # The .deb: committed to the template repository under .github/shadecheck/, or downloaded
      # from the course's URL (a repository or organisation variable SHADECHECK_DEB_URL).
      - name: Install shadecheck
        env:
          SHADECHECK_DEB_URL: ${{ vars.SHADECHECK_DEB_URL }}
        run: |
          set -eu
          deb=$(ls .github/shadecheck/shadecheck_*.deb 2> /dev/null | head -n 1 || true)
          if [ -z "$deb" ]; then
            curl -fsSL -o /tmp/shadecheck.deb "$SHADECHECK_DEB_URL"
            deb=/tmp/shadecheck.deb
          fi
          apt-get install -y -q --no-install-recommends "$(realpath "$deb")"
      # always(): if the install failed, grade.sh still writes a result saying so (score 0).
      - name: shadecheck
        id: shadecheck
        if: always()
        run: bash .github/shadecheck/grade.sh
        env:
          SHADECHECK_BUDGET: 600
          SHADECHECK_MAX_SCORE: 100
      - name: Autograding Reporter
        if: always()
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          SHADECHECK_RESULTS: ${{ steps.shadecheck.outputs.result }}
        with:
          runners: shadecheck
