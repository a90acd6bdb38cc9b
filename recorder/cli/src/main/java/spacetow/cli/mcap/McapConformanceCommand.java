package spacetow.cli.mcap;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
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
import spacetow.cli.DeprecatedSpelling;
import spacetow.cli.ExitCode;
import spacetow.cli.ForceOption;
import spacetow.cli.Outputs;
import spacetow.cli.UserInputException;
import spacetow.files.OutputFile;
import spacetow.files.OutputWriteException;
import spacetow.mcap.conformance.ConformanceRunner;

/** {@code spacetow mcap conformance read|write}: the runners the MCAP conformance suite drives. */
@Command(name = "conformance", mixinStandardHelpOptions = true, description = "MCAP conformance-suite runners.",
        subcommands = {McapConformanceCommand.Read.class, McapConformanceCommand.Write.class})
final class McapConformanceCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Streamed-reader test: the file's records in the suite's JSON form. */
    @Command(name = "read", mixinStandardHelpOptions = true, description = "Print the streamed reader's records of FILE in the conformance JSON form.")
    static final class Read implements Callable<Integer> {
        @Parameters(index = "0", paramLabel = "FILE", description = "An MCAP file.")
        Path file;

        @Spec
        CommandSpec spec;

        @Override
        public Integer call() {
            CliFiles.requireFile(file);
            try (InputStream in = Files.newInputStream(file)) {
                spec.commandLine().getOut().println(new ObjectMapper().writerWithDefaultPrettyPrinter()
                        .writeValueAsString(ConformanceRunner.read(in)));
            } catch (IOException e) {
                throw CliFiles.error(file, e);
            }
            return ExitCode.OK;
        }
    }

    /** Writer test: the file of the variant FILE.json describes. */
    @Command(name = "write", mixinStandardHelpOptions = true, description = "Write the MCAP file of the variant FILE.json describes (its data records "
            + "and features; no compression, all CRCs) to standard output or -o/--out.")
    static final class Write implements Callable<Integer> {
        @Parameters(index = "0", paramLabel = "FILE.json", description = "A conformance-suite JSON file.")
        Path json;

        @Option(names = {"-o", "--out"}, paramLabel = "FILE", description = "Write here instead of standard output"
                + " (- is standard output).")
        Path output;

        @Option(names = "--output", paramLabel = "FILE", hidden = true, description = "Old spelling of --out.")
        Path oldOutput;

        @Spec
        CommandSpec spec;

        @Mixin
        ForceOption force;

        @Override
        public Integer call() throws IOException {
            output = DeprecatedSpelling.either(spec, "--output", "-o/--out", output, oldOutput);
            CliFiles.requireFile(json);
            JsonNode document;
            try {
                document = new ObjectMapper().readTree(json.toFile());
            } catch (JsonProcessingException e) {
                throw new UserInputException(json + ": not valid JSON: " + e.getOriginalMessage());
            } catch (IOException e) {
                throw CliFiles.error(json, e);
            }
            // Build the whole file first, so that bad input leaves no partial output anywhere.
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            try {
                ConformanceRunner.write(document, bytes);
            } catch (IllegalArgumentException | IllegalStateException e) {
                throw new UserInputException(json + ": " + e.getMessage(), e);
            }
            Path target = output == null ? Path.of(OutputFile.STANDARD_OUTPUT) : output;
            try (OutputFile file = Outputs.claimOrStandardOutput("--out", target, force.force(), List.of(json))) {
                try (OutputStream out = file.open()) {
                    bytes.writeTo(out);
                }
                file.commit();
            } catch (OutputWriteException e) {
                throw Outputs.writeFailed("--out", target, e);
            }
            return ExitCode.OK;
        }
    }
}
