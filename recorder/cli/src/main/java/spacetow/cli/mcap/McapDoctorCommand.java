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
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.ReadLimitsMixin;
import spacetow.mcap.DoctorReport;
import spacetow.mcap.McapDoctor;

/** {@code spacetow mcap doctor FILE}: every check, every problem on its own line. */
@Command(name = "doctor", mixinStandardHelpOptions = true, description = "Check every CRC, index, offset, count and ordering rule of a file. "
        + "Exits 0 when the file is clean, 2 with one line per problem otherwise.")
final class McapDoctorCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "The MCAP file.")
    Path file;

    @Spec
    CommandSpec spec;

    @Mixin
    ReadLimitsMixin limits;

    @Override
    public Integer call() {
        CliFiles.requireFile(file);
        DoctorReport report;
        try (SeekableByteChannel channel = Files.newByteChannel(file)) {
            report = McapDoctor.check(channel, limits.readOptions());
        } catch (IOException e) {
            throw CliFiles.error(file, e);
        }
        PrintWriter out = spec.commandLine().getOut();
        if (report.ok()) {
            out.println(file + ": ok (" + report.records() + " records, " + report.chunks() + " chunks, "
                    + report.messages() + " messages)");
            return ExitCode.OK;
        }
        for (String problem : report.problems()) {
            out.println(file + ": " + problem);
        }
        spec.commandLine().getErr().println("spacetow: " + file + ": " + report.problems().size() + " problem"
                + (report.problems().size() == 1 ? "" : "s"));
        return ExitCode.BAD_INPUT;
    }
}
