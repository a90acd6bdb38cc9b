package spacetow.cli.mcap;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.ForceOption;
import spacetow.cli.Outputs;
import spacetow.cli.ReadLimitsMixin;
import spacetow.cli.UserInputException;
import spacetow.files.OutputFile;
import spacetow.files.OutputWriteException;
import spacetow.mcap.Compression;
import spacetow.mcap.McapRecovery;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.RecoveryReport;

/** {@code spacetow mcap recover IN OUT}: every intact record of a damaged file, as a new valid file. */
@Command(name = "recover", mixinStandardHelpOptions = true, description = "Write every intact record of a truncated or damaged file to a new file "
        + "and report what was lost. Exits 0 when nothing was lost, 3 when something was, 2 when nothing could be "
        + "recovered (then OUT is not written).")
final class McapRecoverCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "IN", description = "The damaged MCAP file.")
    Path input;

    @Parameters(index = "1", paramLabel = "OUT", description = "Where to write the recovered file, or - for standard output.")
    Path output;

    @Mixin
    ReadLimitsMixin limits;

    @Mixin
    ForceOption force;

    @Option(names = "--compression", paramLabel = "NAME", description = "Chunk compression of OUT: zstd (default), "
            + "lz4 or none.")
    String compression = "zstd";

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        CliFiles.requireFile(input);
        McapWriterOptions options = McapWriterOptions.builder().compression(compression(compression)).build();
        RecoveryReport report;
        try (OutputFile out = Outputs.claimOrStandardOutput(null, output, force.force(), List.of(input))) {
            report = recover(options, out);
            if (report.nothingRecovered()) {
                print(report, Outputs.reportStream(out, spec.commandLine()));
                spec.commandLine().getErr().println("spacetow: " + input + ": nothing recovered; " + output
                        + " not written");
                return ExitCode.BAD_INPUT;
            }
            out.commit();
            print(report, Outputs.reportStream(out, spec.commandLine()));
        } catch (OutputWriteException e) {
            throw Outputs.writeFailed(null, output, e);
        }
        return report.lossless() ? ExitCode.OK : ExitCode.DIVERGED;
    }

    /** Reads the input, writing what it recovers to {@code out}; a failure to read is blamed on the input. */
    private RecoveryReport recover(McapWriterOptions options, OutputFile out) throws OutputWriteException {
        try (SeekableByteChannel channel = Files.newByteChannel(input); OutputStream stream = out.open()) {
            return McapRecovery.recover(channel, stream, options, limits.readOptions());
        } catch (OutputWriteException e) {
            throw e;
        } catch (IOException e) {
            throw CliFiles.error(input, e);
        }
    }

    static Compression compression(String name) {
        switch (name.toLowerCase(java.util.Locale.ROOT)) {
            case "zstd":
                return Compression.ZSTD;
            case "lz4":
                return Compression.LZ4;
            case "none":
                return Compression.NONE;
            default:
                throw new UserInputException("--compression must be zstd, lz4 or none but was " + name);
        }
    }

    private static void print(RecoveryReport report, PrintWriter out) {
        out.println("recovered: " + report.count("Message") + " messages, " + report.count("Channel") + " channels, "
                + report.count("Schema") + " schemas, " + report.count("Attachment") + " attachments, "
                + report.count("Metadata") + " metadata");
        for (String note : report.notes()) {
            out.println("note: " + note);
        }
        for (String loss : report.losses()) {
            out.println("lost: " + loss);
        }
        out.println(report.lossless() ? "lossless" : "lossy: " + report.bytesLost() + " bytes of input not recovered");
    }
}
