package spacetow.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import picocli.CommandLine.Option;
import spacetow.input.FormatException;
import spacetow.level.OldSpelling;
import spacetow.level.SceneFiles;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;

/**
 * Which level {@code record} runs: a shipped one by number, or any level file of the documented
 * format (docs/level-design.md), validated with file:line:col errors. At most one of the two;
 * without either, the command's default level. {@code play}, which offers a level file beside the
 * shipped levels, reads its file through {@link #levelFileText}.
 */
public final class LevelChoice {
    @Option(names = "--level", paramLabel = "N", description = "Shipped level number, from 1.")
    Integer number;

    @Option(names = "--level-file", paramLabel = "PATH", description = "A level file of the documented format"
            + " (docs/level-design.md) instead of a shipped level.")
    Path file;

    /** Refuses both at once, and neither when {@code required}. */
    public void check(boolean required) {
        if (number != null && file != null) {
            throw new UserInputException("--level and --level-file name two levels; give one of them");
        }
        if (required && number == null && file == null) {
            throw new UserInputException("a level is needed: give --level N (a shipped level) or --level-file PATH");
        }
    }

    /** The level file, or null for a shipped level. */
    public Path file() {
        return file;
    }

    /** The shipped level number ({@code fallback} when none was given). */
    public int number(int fallback) {
        return number == null ? fallback : number;
    }

    /** The files the choice reads (for the rule that no output is an input). */
    public List<Path> inputs() {
        return file == null ? List.of() : List.of(file);
    }

    /** The run of the chosen level from {@code inputName}'s script text. */
    public RunInfo run(int fallback, String inputName, String scriptText, Map<String, String> overrides, long seed,
            Consumer<OldSpelling> oldSpellings) {
        try {
            if (file == null) {
                return Runs.level(number(fallback), inputName, scriptText, overrides, seed);
            }
            String text = TraceFiles.text(file, "level file");
            return Runs.levelFile(file.getFileName().toString(), text, inputName, scriptText, overrides, seed,
                    oldSpellings);
        } catch (FormatException e) {
            throw new UserInputException(e.getMessage(), e);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    /**
     * The text of level file {@code file}, read with the commands' rules for text inputs and checked
     * as a level: a file that is not one is a {@link UserInputException} naming file, line and column.
     * Values spelt as they used to be are told to {@code oldSpellings}.
     */
    public static String levelFileText(Path file, Consumer<OldSpelling> oldSpellings) {
        String text = TraceFiles.text(file, "level file");
        try {
            SceneFiles.parseLevel(file.getFileName().toString(), text, oldSpellings);
        } catch (FormatException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        return text;
    }
}
