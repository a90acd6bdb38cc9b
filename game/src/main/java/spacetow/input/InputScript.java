package spacetow.input;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * An input stream: one {@link InputFrame} per update, in order, with the name of the file it came
 * from. The text form is documented in {@code docs/input-format.md}.
 */
public record InputScript(String name, List<InputFrame> frames) {
    public InputScript {
        // A parsed script's compact list is already immutable; copying it would take four times its memory.
        frames = frames instanceof FrameList ? frames : List.copyOf(frames);
    }

    /** Reads and parses a script file; the file's name is used in error messages. */
    public static InputScript read(Path file) throws IOException {
        String text = Files.readString(file, StandardCharsets.UTF_8);
        return parse(file.getFileName().toString(), text);
    }

    /** Parses script text; {@code name} is used in error messages. */
    public static InputScript parse(String name, String text) {
        return new InputScript(name, new InputScriptParser(name, text).parse());
    }

    /** The script text, one run-length segment per line, as {@link InputScriptWriter} writes it. */
    public String toText() {
        return InputScriptWriter.write(frames);
    }

    public int size() {
        return frames.size();
    }

    public InputFrame frame(int update) {
        return frames.get(update);
    }
}
