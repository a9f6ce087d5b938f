// Issue 13, hangs and runaway work: every numeric option has a stated domain checked before the
// work starts; every iterative algorithm has a cap. Placeholder until the probes land.
#include "probe.h"

class ProbeNumericDomains : public QObject {
    Q_OBJECT
private slots:
    void infiniteGainIsRefusedNotLoopedOn()
    {
        const probe::Result result = probe::run({"step", "--loop", "kit", "--kp", "1e304"});
        PROBE_EXPECT(result, 2, "--kp");
    }
};

QTEST_GUILESS_MAIN(ProbeNumericDomains)
#include "probe_numeric_domains.moc"
