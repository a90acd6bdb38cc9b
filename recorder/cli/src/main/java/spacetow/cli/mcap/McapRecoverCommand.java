package spacetow.cli.mcap;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.ReadLimitsMixin;
import spacetow.cli.UserInputException;
import spacetow.mcap.Compression;
import spacetow.mcap.McapRecovery;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.RecoveryReport;

/** {@code spacetow mcap recover IN OUT}: every intact record of a damaged file, as a new valid file. */
@Command(name = "recover", mixinStandardHelpOptions = true, description = "Write every intact record of a truncated or damaged file to a new file "
        + "and report what was lost. Exits 0 when nothing was lost, 3 when something was, 1 when nothing could be "
        + "recovered (then OUT is not written).")
final class McapRecoverCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "IN", description = "The damaged MCAP file.")
    Path input;

    @Parameters(index = "1", paramLabel = "OUT", description = "Where to write the recovered file.")
    Path output;

    @Option(names = "--compression", paramLabel = "NAME", description = "Chunk compression of OUT: zstd (default), "
            + "lz4 or none.")
    String compression = "zstd";

    @Spec
    CommandSpec spec;

    @Mixin
    ReadLimitsMixin limits;

    @Override
    public Integer call() throws IOException {
        CliFiles.requireFile(input);
        McapWriterOptions options = McapWriterOptions.builder().compression(compression(compression)).build();
        if (Files.exists(output) && Files.isSameFile(input, output)) {
            throw new UserInputException(output + ": OUT must differ from IN");
        }
        RecoveryReport[] report = new RecoveryReport[1];
        try (SeekableByteChannel channel = Files.newByteChannel(input)) {
            CliFiles.writeAtomically(output, out -> {
                report[0] = McapRecovery.recover(channel, out, options, limits.readOptions());
                if (report[0].nothingRecovered()) {
                    throw new NothingRecovered();
                }
            });
        } catch (NothingRecovered e) {
            print(report[0]);
            spec.commandLine().getErr().println("spacetow: " + input + ": nothing recovered; " + output + " not written");
            return ExitCode.INTERNAL;
        } catch (IOException e) {
            throw CliFiles.error(input, e);
        }
        print(report[0]);
        return report[0].lossless() ? ExitCode.OK : ExitCode.DIVERGED;
    }

    static Compression compression(String name) {
        switch (name) {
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

    private void print(RecoveryReport report) {
        PrintWriter out = spec.commandLine().getOut();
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

    /** Aborts the atomic write when there is nothing worth writing. */
    private static final class NothingRecovered extends IOException {
        private static final long serialVersionUID = 1L;
    }
}
