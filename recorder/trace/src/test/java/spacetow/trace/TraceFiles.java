package spacetow.trace;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import spacetow.input.InputScript;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.Message;
import spacetow.mcap.ReadOptions;

/** Test inputs from the repository: fixture scenes and input scripts. */
final class TraceFiles {
    private TraceFiles() {
    }

    static Path root() {
        String root = System.getProperty("spacetow.repo.root");
        return root == null ? Path.of("..").toAbsolutePath().normalize() : Path.of(root);
    }

    static RunInfo pendulum() {
        return scene("pendulum.json");
    }

    static RunInfo scene(String name) {
        Path file = root().resolve("fixtures/scenes").resolve(name);
        return Runs.scene(name, read(file), Map.of());
    }

    static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The fixture input scripts for level {@code number}: fixtures/inputs/level{number}*.txt, in name order. */
    static List<Path> scripts(int number) {
        Path dir = root().resolve("fixtures/inputs");
        if (!Files.isDirectory(dir)) {
            return List.of();
        }
        try (Stream<Path> files = Files.list(dir)) {
            List<Path> matching = new ArrayList<>();
            files.filter(p -> {
                String n = p.getFileName().toString();
                return n.startsWith("level" + number) && !Character.isDigit(n.charAt(("level" + number).length()));
            }).sorted().forEach(matching::add);
            return matching;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** fixtures/inputs/level{number}-{kind}.txt. */
    static Path script(int number, String kind) {
        Path file = root().resolve("fixtures/inputs/level" + number + "-" + kind + ".txt");
        if (!Files.isRegularFile(file)) {
            throw new IllegalStateException("missing fixture script " + file);
        }
        return file;
    }

    static InputScript script(Path file) {
        try {
            return InputScript.read(file);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Every message of an MCAP file in file order (chunk boundaries and summary left out). */
    static List<Message> messages(Path file) {
        List<Message> messages = new ArrayList<>();
        try (InputStream in = Files.newInputStream(file)) {
            McapStreamReader reader = new McapStreamReader(in, ReadOptions.defaults());
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                if (r instanceof Message m) {
                    messages.add(m);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return messages;
    }
}
