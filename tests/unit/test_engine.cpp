// The event engine and clock domains: integer-ps time, deterministic order,
// frequency changes.
#include <catch2/catch.hpp>

#include <vector>

#include "sim/engine/clock_domain.h"
#include "sim/engine/engine.h"

using namespace gap8;

namespace {

struct Recorder {
    std::vector<int>* log;
    int id;
    void fire() { log->push_back(id); }
};

} // namespace

TEST_CASE("clock domain converts cycles to ps exactly", "[engine]") {
    ClockDomain fc("fc", 250'000'000);
    CHECK(fc.time_of_cycle(0) == 0);
    CHECK(fc.time_of_cycle(1) == 4000);
    CHECK(fc.time_of_cycle(250'000'000) == kPsPerSecond);
    CHECK(fc.cycle_at(4000) == 1);
    CHECK(fc.cycle_at(4001) == 2);
    CHECK(fc.cycle_at(3999) == 1);

    // 175 MHz: the period is not an integer number of ps; times are floored, not accumulated.
    ClockDomain cl("cl", 175'000'000);
    CHECK(cl.time_of_cycle(7) == 40000);                                 // 7 / 175 MHz = 40 ns exactly
    CHECK(cl.time_of_cycle(1) == 5714);                                  // 5714.28...
    CHECK(cl.time_of_cycle(175'000'000ull * 100) == 100 * kPsPerSecond); // no drift over 100 s
    for (uint64_t c : {0ull, 1ull, 2ull, 3ull, 1000ull, 123456789ull}) {
        CHECK(cl.cycle_at(cl.time_of_cycle(c)) == c);
        CHECK(cl.cycle_at(cl.time_of_cycle(c) + 1) == c + 1);
    }
}

TEST_CASE("a frequency change keeps past cycles and applies the new period after", "[engine]") {
    ClockDomain d("d", 100'000'000); // 10 ns
    CHECK(d.time_of_cycle(10) == 100'000);
    d.set_frequency(200'000'000, 100'000); // at cycle 10, switch to 5 ns
    CHECK(d.time_of_cycle(10) == 100'000);
    CHECK(d.time_of_cycle(12) == 110'000);
    CHECK(d.cycle_at(110'000) == 12);
    // A change between two edges takes effect at the next edge.
    d.set_frequency(50'000'000, 111'000); // next edge is cycle 13 at 115 ns
    CHECK(d.time_of_cycle(13) == 115'000);
    CHECK(d.time_of_cycle(14) == 135'000);
}

TEST_CASE("events run in time order, and in scheduling order at the same time", "[engine]") {
    Engine e;
    std::vector<int> log;
    Recorder r1{&log, 1}, r2{&log, 2}, r3{&log, 3};
    Event e1 = Event::bind<Recorder, &Recorder::fire>(&r1);
    Event e2 = Event::bind<Recorder, &Recorder::fire>(&r2);
    Event e3 = Event::bind<Recorder, &Recorder::fire>(&r3);
    e.schedule_at(e3, 500);
    e.schedule_at(e2, 100);
    e.schedule_at(e1, 100);
    e.run();
    CHECK(log == std::vector<int>{2, 1, 3});
    CHECK(e.now() == 500);
    CHECK(e.idle());
}

TEST_CASE("rescheduling and cancelling an event", "[engine]") {
    Engine e;
    std::vector<int> log;
    Recorder r1{&log, 1}, r2{&log, 2};
    Event e1 = Event::bind<Recorder, &Recorder::fire>(&r1);
    Event e2 = Event::bind<Recorder, &Recorder::fire>(&r2);
    e.schedule_at(e1, 100);
    e.schedule_at(e1, 300); // moves it: it runs once, at 300
    e.schedule_at(e2, 200);
    e.cancel(e2);
    CHECK(e.next_event_time() == 300);
    e.run();
    CHECK(log == std::vector<int>{1});
    CHECK(e.now() == 300);
    CHECK_THROWS(e.schedule_at(e1, 299)); // no scheduling into the past
}

TEST_CASE("run(until) stops before later events and a clock domain schedules in its own cycles", "[engine]") {
    Engine e;
    std::vector<int> log;
    Recorder r1{&log, 1};
    Event e1 = Event::bind<Recorder, &Recorder::fire>(&r1);
    ClockDomain cl("cl", 175'000'000);
    e.schedule_at_cycle(e1, cl, 7);
    e.run(39'999);
    CHECK(log.empty());
    e.run(40'000);
    CHECK(log == std::vector<int>{1});
}
