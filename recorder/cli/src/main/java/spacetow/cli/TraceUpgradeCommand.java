package spacetow.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.files.OutputFile;
import spacetow.mcap.McapFormatException;
import spacetow.trace.TraceOverview;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceUpgrade;

/**
 * {@code spacetow trace upgrade IN OUT}: a format-1 trace converted to format 2, every value
 * unchanged, or a format-2 trace re-hashed with this engine's state-hash definition.
 */
@Command(name = "upgrade", mixinStandardHelpOptions = true,
        description = "Convert a format-1 trace to format 2: every message keeps its channel, sequence, log time and"
                + " exact values. The Foxglove channels of format 1 are left out (re-record with --foxglove)."
                + " A format-2 trace is copied as it is. Either way, state hashes of another definition than this"
                + " engine's (hash_version) are recomputed by re-simulating when every state matches by its bits,"
                + " else kept, saying why; a second line says which. OUT is written atomically and never IN.")
final class TraceUpgradeCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "IN", description = "Trace to read (format 1 or 2).")
    Path in;

    @Parameters(index = "1", paramLabel = "OUT", description = "Format-2 trace to write.")
    Path out;

    @Mixin
    ForceOption force;

    @Mixin
    ReadLimitsMixin limits;

    @Override
    public Integer call() throws IOException {
        // Checked (every message decoded, none kept) before the output is claimed: a bad trace is one line.
        TraceOverview trace = TraceFiles.overview(in, limits);
        TraceUpgrade.Result result;
        try (OutputFile file = Outputs.claim(null, out, force.force(), List.of(in))) {
            result = TraceUpgrade.upgrade(in, limits.readOptions(), file);
        } catch (TraceFormatException e) {
            throw new UserInputException(in + ": " + e.getMessage(), e);
        } catch (McapFormatException e) {
            throw new UserInputException(in + ": not a readable MCAP file: " + e.getMessage(), e);
        } catch (IOException e) {
            throw Outputs.writeFailed(null, out, e);
        }
        spec.commandLine().getOut().println("upgraded " + in + (result.fromVersion() == 1 ? " to format 2: "
                : " (already format 2, records copied): ") + result.messages() + " messages, " + trace.updates()
                + " updates -> " + out);
        spec.commandLine().getOut().println(result.hashes());
        return ExitCode.OK;
    }
}
