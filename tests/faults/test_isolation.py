"""Two graphs flown at once on one machine never see each other: each in its own domain,
each bag complete (every step once) and holding only its own graph's commands."""
from faults.harness import Graph, bag_messages
from ros.support import require_ros

STEPS = 500


def test_two_graphs_at_once_record_two_complete_distinct_bags(tmp_path):
    require_ros()
    graphs = {law: Graph(tmp_path, "--duration", "5", "--law", law, "--quiet", bag=law, hold=False) for law in ("hb", "tbc")}
    codes = {law: g.finish() for law, g in graphs.items()}
    assert codes == {"hb": 0, "tbc": 0}, {law: g.text() for law, g in graphs.items()}
    assert graphs["hb"].domain != graphs["tbc"].domain
    bags = {law: bag_messages(g.bag) for law, g in graphs.items()}
    for law, msgs in bags.items():
        assert [m.step for m in msgs["/hfv/state"]] == list(range(STEPS + 1)), law
        for topic in ("/hfv/velocity/command", "/hfv/altitude/command"):
            assert [m.step for m in msgs[topic]] == list(range(STEPS)), (law, topic)
            assert {m.law for m in msgs[topic]} == {law}, (law, topic)  # no command of the other graph
        assert graphs[law].orphans() == []
    # the same trim start, two laws: the commands and so the flights part (near trim, slightly)
    hb, tbc = (bags[law]["/hfv/altitude/command"] for law in ("hb", "tbc"))
    assert sum(a.elevator != b.elevator for a, b in zip(hb, tbc)) > STEPS // 2
