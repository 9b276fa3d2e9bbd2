/** Entry point: builds the page chrome once, then swaps pages on hash changes. */
import './app/styles.css';
import { startApp } from './app/app';

startApp(document.getElementById('app') ?? document.body);
