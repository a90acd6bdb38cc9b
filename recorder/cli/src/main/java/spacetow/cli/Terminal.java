package spacetow.cli;

import java.io.Console;
import java.lang.reflect.InvocationTargetException;

/** Whether standard output is an interactive terminal, so long runs show progress only there. */
final class Terminal {
    private Terminal() {
    }

    static boolean interactive() {
        Console console = System.console();
        if (console == null) {
            return false;
        }
        // From JDK 22 a console may exist with redirected streams; Console.isTerminal() tells.
        try {
            return (Boolean) Console.class.getMethod("isTerminal").invoke(console);
        } catch (NoSuchMethodException e) {
            return true;
        } catch (IllegalAccessException | InvocationTargetException e) {
            return false;
        }
    }
}
