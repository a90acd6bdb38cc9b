package spacetow.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import spacetow.mcap.McapTestFiles;

/**
 * The inputs the tests of the writing commands give them, made once per test class in its
 * folder: a 30-update input script, the pendulum scene, a level-1 trace recorded from the script
 * (shared by every command that reads one) and an MCAP conformance description.
 */
public record WriterInputs(Path script, Path scene, Path trace, Path conformanceJson) {
    /** Writes the inputs into {@code dir}, recording the trace through the CLI. */
    public static WriterInputs in(Path dir) throws IOException {
        Path script = Files.writeString(dir.resolve("short.txt"), "30 up\n");
        Path scene = Files.copy(repo("fixtures/scenes/pendulum.json"), dir.resolve("pendulum.json"));
        Path trace = dir.resolve("level1.mcap");
        CliRun.runOk(new String[] {"record", "--level", "1", "--input", script.toString(), "--out", trace.toString()});
        return new WriterInputs(script, scene, trace,
                McapTestFiles.corpus().resolve("OneMessage/OneMessage-ch-chx-mx-rch-rsh-st-sum.json"));
    }

    /** A file of the repository, by its path from the root. */
    public static Path repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "../..")).resolve(relative);
    }
}
