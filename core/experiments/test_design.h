#pragma once
// Which test comes next. A design is a pure function of the tests completed so far (in order),
// so a session resumed from its journal asks for exactly the tests an uninterrupted run would.
#include <memory>
#include <optional>
#include <vector>

#include "experiments/sweep_plan.h"
#include "experiments/sweep_result.h"

namespace finlab {

struct DesignOutlook {
    std::vector<TailWaveform> known;  // the tests that will come next, in order
    std::size_t unknown_upper = 0;    // at most this many more, chosen later from the results
};

class TestDesign {
public:
    virtual ~TestDesign() = default;
    virtual std::optional<TailWaveform> next(const std::vector<TestResult>& done) const;
    virtual DesignOutlook outlook(const std::vector<TestResult>& done) const = 0;
};

// Every allowed grid point of the plan, in the plan's order.
class GridDesign final : public TestDesign {
public:
    explicit GridDesign(const SweepPlan& plan) : points_(plan.gridPoints()) {}
    DesignOutlook outlook(const std::vector<TestResult>& done) const override;
    std::size_t size() const { return points_.size(); }

private:
    std::vector<TailWaveform> points_;
};

// The design a plan's strategy asks for.
std::unique_ptr<TestDesign> makeDesign(const SweepPlan& plan);

// Estimated tank time of the tests still to come.
double estimatedTimeLeftS(const SweepPlan& plan, const DesignOutlook& outlook);

}  // namespace finlab
