// junit.xml: a report as CI systems (GitLab, Jenkins, GitHub actions' test reporters) read it.
// The mapping of statuses to JUnit elements is in docs/report.md.
#pragma once

#include <string>

#include "harness/report/report.h"

namespace shadecheck {

/// The JUnit XML document of `report`: one <testsuite> per submission (one for `run`), one
/// <testcase> per case in run order; fail -> <failure>, error -> <error>, skip and xfail ->
/// <skipped>. Text is escaped and made valid XML 1.0.
std::string JunitXml(const Report& report);

}  // namespace shadecheck
