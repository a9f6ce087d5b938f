// Command-line front end: option parsing and the exit-code contract (exit 2 for bad input, 4 for a
// refused computation, one line naming it).
#include "app/cli/cli_args.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/common/progress.h"
#include "testutils.h"

#include <sstream>
#include <type_traits>

using namespace ardrone::cli;

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void parsesValuesFlagsAndInlineValues()
    {
        const std::vector<OptionSpec> spec = {valueOption("kp", "K", "gain"),
                                              flagOption("json", "JSON"),
                                              repeatedOption("data", "FILE", "data")};
        const CliArgs args({"--kp", "2.5", "--json", "--data=a.mat", "--data", "b.mat"}, spec);
        ARDRONE_COMPARE_NEAR(args.number("kp", 0.0), 2.5, 0.0);
        QVERIFY(args.has("json"));
        QCOMPARE(args.all("data").size(), std::size_t(2));
        QCOMPARE(args.all("data")[1], std::string("b.mat"));
        ARDRONE_COMPARE_NEAR(args.number("kd", 7.0), 7.0, 0.0);
    }
    void rejectsUnknownMissingAndMalformed()
    {
        const std::vector<OptionSpec> spec = {valueOption("kp", "K", "gain"),
                                              flagOption("json", "JSON")};
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, CliArgs({"--nope"}, spec));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, CliArgs({"--kp"}, spec));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, CliArgs({"--kp", "1", "--kp", "2"}, spec));
        const CliArgs args({"--kp", "1.5x"}, spec);
        try {
            args.number("kp", 0.0);
            QFAIL("a malformed number was accepted");
        } catch (const ardrone::InputError& error) {
            QVERIFY(std::string(error.what()).find("--kp") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, parseNumber("nan", "x"));
    }
    void badOptionGivesExitTwoAndOneLine()
    {
        std::ostringstream out, err;
        const int code = runCommand(modelCommand, {"--no-such-option"}, out, err);
        QCOMPARE(code, 2);
        const std::string message = err.str();
        QVERIFY(message.find("--no-such-option") != std::string::npos);
        QCOMPARE(std::count(message.begin(), message.end(), '\n'), 1L);
    }
    void refusedComputationGivesExitFourAndOneLine()
    {
        // A command whose core refuses the computation (as lti/ident do with ComputationError).
        const Command refusing{
            "refuse", "", "", {}, [](const CliArgs&, std::ostream&, std::ostream&) -> int {
                throw ardrone::ComputationError("the closed loop is unstable");
            }};
        std::ostringstream out, err;
        const int code = runCommand(refusing, {}, out, err);
        QCOMPARE(code, kExitComputationRefused);
        QCOMPARE(code, 4);
        QCOMPARE(err.str(), std::string("ardrone-lab refuse: the closed loop is unstable\n"));
        QVERIFY(out.str().empty());
    }
    void helpListsTheExitCodes()
    {
        const std::string help = programHelp();
        QVERIFY(help.find("2 bad input") != std::string::npos);
        QVERIFY(help.find("4 computation refused") != std::string::npos);
    }
    void cancelledIsAStdException()
    {
        static_assert(std::is_base_of_v<std::exception, ardrone::Cancelled>);
        const ardrone::Cancelled cancelled;
        QCOMPARE(std::string(cancelled.what()), std::string("cancelled"));
    }
    void everyCommandHasHelp()
    {
        for (const Command* command : allCommands()) {
            std::ostringstream out, err;
            QCOMPARE(runCommand(*command, {"--help"}, out, err), 0);
            QVERIFY(out.str().find("usage: ardrone-lab " + command->name) == 0);
        }
    }
};

QTEST_APPLESS_MAIN(TestCli)
#include "test_cli.moc"
