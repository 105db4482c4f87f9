# Included by ctest after the GoogleTest cases are discovered: the cases that
# take longest (seconds of the release build, measured 2026-12-16 in a full
# `.ci/run`), so that `ctest -j2` starts them first. A clean clone has no
# CTestCostData.txt, and without costs ctest runs in file order, which left
# the slowest case (the random golden report, 90 s) for the end and one core
# idle behind it. A name a build does not have is ignored; value-
# parameterised cases carry their parameter in the name.
set(clm_slow_tests
    "DataScenarios/GoldenReport.VerifyPrintsTheCheckedReport/random  # GetParam() = \"random\"" 96
    "Issue15.NearlyHalfTurnOnTheChordWorstCaseRuns" 80
    "Issue15.NearlyHalfTurnArcVerifiesWithoutNaN" 58
    "TeamSearchPlanners.LeastSpeedTeamIsNoSlowerThanTheFixedLaneStrategies" 56
    "CertifiedPlanners.LeastSpeedBeatsClmCertifiedOnATightCurve" 42
    "TeamSearchPlanners.TeamClaimsSurviveThePlanFile" 41
    "TeamSearchPlanners.LeastSpeedTeamIsCertifiedCompleteAtItsClaim" 40
    "CertifiedPlanners.LeastSpeedFliesLaneBlocksOnATightCurve" 39
    "TeamSearchPlannersTest.RouteSearchInEachLaneIsCertifiedAgainAndBeatsFixedLanes" 39
    "CertifiedPlanners.LowerBoundHoldsBelowEveryCertifiedSpeed" 39
    "PlanSwaths.TemporalVerifierGivesTheSameResultWithTheSpatialSwathsOrItsOwn" 36
    "CertifiedPlanners.AFalseClaimIsFoundOut" 31
    "CertifiedPlannersTest.MaxCoverageComesNearTheSweepCeilingOnAWideArc" 30
    "CertifiedPlannersTest.LeastSpeedVerifiesTheLaneBlockBeamWithTransferChordsApart" 30
    "CertifiedPlannersTest.MaxCoverageSpacesTraversalsBeyondTheOuterChordWhereAnOuterTransferJoinsThem" 15
    "CertifiedPlannersTest.MaxCoverageNearCompleteIsCompleteWhereLeastSpeedIs" 29
    "CertifiedPlannersTest.MaxCoverageFastEnoughTakesLeastSpeedsCompletePlanFirst" 20
    "CertifiedPlannersTest.MaxCoverageFastButIncompleteStillSearchesAndKeepsTheBetterPlan" 120
    "TeamSearchPlannersTest.MaxCoverageTeamIsCertifiedAtItsClaimAndCoversNoLessThanBalancedLanes" 29
    "DataScenarios/GoldenReport.FiguresAgreeWithAnIndependentModel/random  # GetParam() = \"random\"" 29
    "CertifiedPlanners.LeastSpeedPlanIsCertifiedCompleteAtItsClaim" 28
    "DataScenarios/GoldenReport.VerifyPrintsTheCheckedReport/worst_single_arc_chord  # GetParam() = \"worst_single_arc_chord\"" 23
    "FailureTimeline.ChordWorstCaseMatchesTheModelAtEventTimes" 25
    "Theorem3.ClmCertifiedOnEveryScenario" 21
    "RoutePolish.NeedsLessSpeedByTheModelAndLeavesNoGap" 15
    "RoutePolish.BlocksOfTwoColumnsEndBelowSingleColumnMoves" 15
    "RoutePolish.FlatteningEndsLexicographicallyBelowThePlainDescent" 15
    "RoutePolish.APlainDescentAfterFlatteningEndsLower" 10
    "RoutePolish.ShiftingSuffixesEndsBelowBlockMovesAlone" 25)
list(LENGTH clm_slow_tests count)
math(EXPR last "${count} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET clm_slow_tests ${i} name)
  list(GET clm_slow_tests ${j} seconds)
  set_tests_properties("${name}" PROPERTIES COST ${seconds})
endforeach()
