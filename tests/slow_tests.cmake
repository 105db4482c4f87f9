# Included by ctest after the GoogleTest cases are discovered: the cases that
# take longest (seconds of the release build, measured 2026-12-16 in a full
# `.ci/run`), so that `ctest -j2` starts them first. A clean clone has no
# CTestCostData.txt, and without costs ctest runs in file order, which left
# the slowest case (the random golden report, 90 s) for the end and one core
# idle behind it. A name a build does not have is ignored.
foreach(entry
    "DataScenarios/GoldenReport.VerifyPrintsTheCheckedReport/random=96"
    "Issue15.NearlyHalfTurnOnTheChordWorstCaseRuns=80"
    "Issue15.NearlyHalfTurnArcVerifiesWithoutNaN=58"
    "TeamSearchPlanners.LeastSpeedTeamIsNoSlowerThanTheFixedLaneStrategies=56"
    "CertifiedPlanners.LeastSpeedBeatsClmCertifiedOnATightCurve=42"
    "TeamSearchPlanners.TeamClaimsSurviveThePlanFile=41"
    "TeamSearchPlanners.LeastSpeedTeamIsCertifiedCompleteAtItsClaim=40"
    "CertifiedPlanners.LeastSpeedFliesLaneBlocksOnATightCurve=39"
    "TeamSearchPlannersTest.RouteSearchInEachLaneIsCertifiedAgainAndBeatsFixedLanes=39"
    "CertifiedPlanners.LowerBoundHoldsBelowEveryCertifiedSpeed=39"
    "PlanSwaths.TemporalVerifierGivesTheSameResultWithTheSpatialSwathsOrItsOwn=36"
    "CertifiedPlanners.AFalseClaimIsFoundOut=31"
    "TeamSearchPlannersTest.MaxCoverageTeamIsCertifiedAtItsClaimAndCoversNoLessThanBalancedLanes=29"
    "DataScenarios/GoldenReport.FiguresAgreeWithAnIndependentModel/random=29"
    "CertifiedPlanners.LeastSpeedPlanIsCertifiedCompleteAtItsClaim=28"
    "DataScenarios/GoldenReport.VerifyPrintsTheCheckedReport/worst_single_arc_chord=23"
    "FailureTimeline.ChordWorstCaseMatchesTheModelAtEventTimes=25"
    "Theorem3.ClmCertifiedOnEveryScenario=21")
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 name)
  list(GET pair 1 seconds)
  set_tests_properties("${name}" PROPERTIES COST ${seconds})
endforeach()
