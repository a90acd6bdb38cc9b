package spacetow.cli;

import java.util.List;

/**
 * The line a command stopped by Ctrl-C or a kill prints before it exits (130 for SIGINT, 143 for
 * SIGTERM: the JVM's own codes): what happened to every output it was writing.
 */
final class Interruption {
    private Interruption() {
    }

    static String report(List<String> outputs) {
        if (outputs.isEmpty()) {
            return "spacetow: interrupted; nothing was being written";
        }
        String kept = outputs.stream().anyMatch(s -> s.contains(" is kept in "))
                ? " (recover a kept trace with 'spacetow mcap recover PARTIAL OUT.mcap')" : "";
        return "spacetow: interrupted; " + String.join("; ", outputs) + kept;
    }
}
